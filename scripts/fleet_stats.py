#!/usr/bin/python3
"""Per-fleet-size statistics of sec5 runs with drawn fleets (data/campaigns/fleets.toml), from
the finished run files of one or more directories (a campaign directory, its runs/ folder, or a
folder of single runs such as the Simbody re-runs of its failures).

usage: /usr/bin/python3 scripts/fleet_stats.py DIR [DIR ...]

Groups the runs by (plant, N, controller.switch_guard) as each file's /config says, and prints
per group: ok / runs; over the ok runs the mean and the max of the mean |e_p| over the last 5 s
of L2 and of the max tension; the max tension of every finished run; over the ok runs the
longest time with a slack cable and the largest |e_p| after P3; then each failure: file,
the fleet (ring radius, masses, cable lengths, smallest a_j), its message, the P3 switch time,
the time with a slack cable, the largest |r_j| and the time at a tilt or thrust limit.
"""
import glob
import os
import sys
import numpy as np

from run_files import read_finished as read


def files_of(d):
    if os.path.isfile(d):
        return [d]
    runs = os.path.join(d, "runs")
    return sorted(glob.glob(os.path.join(runs if os.path.isdir(runs) else d, "*.h5")))


def describe(config):
    q = config["quadrotor"]
    radius = np.hypot(*q[0]["anchor_m"][:2])
    masses = [x["mass_kg"] for x in q]
    lengths = [x["cable_length_m"] for x in q]
    weights = config.get("controller", {}).get("weights", [1.0 / len(q)])
    return (f"R {radius:.3f} m, m_j {min(masses):.2f}-{max(masses):.2f} kg, "
            f"l_j {min(lengths):.3f}-{max(lengths):.3f} m, min a_j {min(weights):.3f}")


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    groups = {}
    for d in sys.argv[1:]:
        for path in files_of(d):
            r = read(path)
            if r is None:
                continue
            status, config, summary = r
            key = (config["plant"], len(config["quadrotor"]), config["controller"]["switch_guard"])
            groups.setdefault(key, []).append((path, status, config, summary))
    print(f"{'plant':8s} {'N':>2s} {'guard':6s} {'ok/runs':>8s} {'L2 last5s mean/max (m)':>24s} "
          f"{'max T ok mean/max (N)':>22s} {'max T all (N)':>13s} {'slack ok max (s)':>16s} "
          f"{'after P3 ok max (m)':>19s}")
    for key in sorted(groups):
        rs = groups[key]
        ok = [r for r in rs if r[1] == "ok"]
        l2 = np.array([r[3]["mean_path_error_last5s_L2_m"] for r in ok])
        tension = np.array([r[3]["max_tension_N"] for r in ok])
        t_all = max(r[3].get("max_tension_N", float("nan")) for r in rs)
        slack = max((r[3]["time_slack_s"] for r in ok), default=float("nan"))
        after = max((r[3]["max_path_error_after_P3_m"] for r in ok), default=float("nan"))
        l2_text = f"{l2.mean():.4f} / {l2.max():.4f}" if len(ok) else "-"
        t_text = f"{tension.mean():.2f} / {tension.max():.2f}" if len(ok) else "-"
        print(f"{key[0]:8s} {key[1]:2d} {key[2]:6s} {len(ok):3d}/{len(rs):<4d} {l2_text:>24s} {t_text:>22s} "
              f"{t_all:13.4g} {slack:16.3f} {after:19.3f}")
    for key in sorted(groups):
        for path, status, config, m in groups[key]:
            if status != "ok":
                print(f"\n{key[0]} N = {key[1]} {key[2]}: {os.path.basename(path)}: {describe(config)}\n  {status}")
                print(f"  P3 switch at {m.get('switch_time_P3_s', float('nan')):.3f} s; slack cable for "
                      f"{m.get('time_slack_s', float('nan')):.3f} s; max |r_j| {m.get('max_cable_tip_m', float('nan')):.3f} m; "
                      f"saturated for {m.get('time_saturated_s', float('nan')):.3f} s")


if __name__ == "__main__":
    main()
