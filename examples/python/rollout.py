#!/usr/bin/python3
"""A payload-mass sweep of sec5 on the Kane model, as one slung.rollout: the
runs share a pool of C++ threads in this process, keep their data in memory,
and come back as arrays stacked runs x samples x ...

    PYTHONPATH=build/python /usr/bin/python3 examples/python/rollout.py [--runs N] [--t-final S]
"""
import argparse

import numpy as np

import slung


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=4, help="runs in the sweep (default 4)")
    parser.add_argument("--t-final", type=float, default=5.0, help="simulated time per run, s")
    parser.add_argument("--threads", type=int, default=None, help="C++ threads (default: CPUs)")
    args = parser.parse_args()

    masses_kg = np.linspace(1.1, 1.5, args.runs)
    configs = [{"plant": "kane", "t_final_s": args.t_final, "payload.mass_kg": float(m)}
               for m in masses_kg]
    r = slung.rollout("sec5", configs, threads=args.threads,
                      keep=["plant/t", "plant/payload_position", "summary/max_tension_N"])
    x = r["plant/payload_position"]           # runs x samples x 3, m, F_I (NED)
    drift_m = np.linalg.norm(x[:, -1] - x[:, 0], axis=1)
    print(f"{len(r)} runs, statuses: {sorted(set(r.status))}, samples per run: "
          f"{r.rows['plant/payload_position'].tolist()}")
    print("payload.mass_kg  max_tension_N  payload_travel_m")
    for m, tension, d in zip(masses_kg, r["summary/max_tension_N"], drift_m):
        print(f"{m:15.3f}  {tension:13.3f}  {d:16.4f}")


if __name__ == "__main__":
    main()
