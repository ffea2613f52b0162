#!/usr/bin/python3
"""Writes the run files, a campaign directory and the `slung view` pages that
the viewer, browser and Python package tests read.

usage: /usr/bin/python3 make_fixtures.py SLUNG_BINARY OUTDIR

OUTDIR/
  run.h5        sec6-position on the Kane model, 12 s (a controller group; the step at 10 s)
  compare.h5    slung compare hover-perturbed, 1 s (/simbody, /kane, /deviation)
  slack.h5      hover-perturbed on the Simbody plant with an upward 60 N gust on the
                payload over 0.2-0.4 s: every cable goes slack and re-tensions
  killed.h5.partial   a sec5 run (Kane) killed with SIGKILL after its first flush
  not_hdf5.h5, not_slung.h5   a text file and an HDF5 file that Slung did not write
  campaign/     spec.toml, runs/NNNNN.{toml,h5} (payload.mass_kg = 0.3, 0.4, 0.5),
                summary.csv with a 4th row whose run has no file yet
  pages/{run,compare,slack,partial,campaign}.html   written by `slung view`
"""
import csv
import os
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np


def slung(binary, *args, check=True):
    result = subprocess.run([binary, *args], capture_output=True, text=True)
    if check and result.returncode != 0:
        sys.exit(f"slung {' '.join(args)} failed ({result.returncode}):\n{result.stderr}")
    return result


def killed_run(binary, out):
    """Kills a sec5 run held at t = 2 s (SLUNG_TEST_HOLD: the hold flushed
    every row so far into the .partial)."""
    partial, hold = out + ".partial", out + ".hold"
    env = dict(os.environ, SLUNG_TEST_HOLD=f"2:{hold}")
    proc = subprocess.Popen([binary, "run", "sec5", "--set", "plant=kane", "--out", out],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    deadline = time.time() + 120
    try:
        while time.time() < deadline and proc.poll() is None and not os.path.exists(hold):
            time.sleep(0.01)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    if not os.path.exists(hold) or not os.path.exists(partial) or os.path.exists(out):
        sys.exit("the held sec5 run left no .partial file")
    os.remove(hold)


def campaign(binary, root):
    runs = os.path.join(root, "runs")
    os.makedirs(runs)
    with open(os.path.join(root, "spec.toml"), "w") as f:
        f.write('experiment = "hover-perturbed"\n[base]\nplant = "kane"\nt_final_s = 1.0\n'
                '[vary]\n"payload.mass_kg" = [0.3, 0.4, 0.5]\n')
    rows = []
    for n, mass in enumerate([0.3, 0.4, 0.5]):
        stem = os.path.join(runs, f"{n:05d}")
        sets = ["--set", "plant=kane", "--set", f"payload.mass_kg={mass}", "--t-final", "1",
                "--seed", str(n + 1)]
        with open(stem + ".toml", "w") as f:
            f.write(slung(binary, "config", "hover-perturbed", *sets).stdout)
        start = time.time()
        slung(binary, "run", "hover-perturbed", "--config", stem + ".toml", "--out", stem + ".h5")
        with h5py.File(stem + ".h5", "r") as f:
            max_tension = float(np.max(f["plant/cable_tension"][()]))
        rows.append([n, "ok", n + 1, mass, max_tension, round(time.time() - start, 3)])
    rows.append([3, "pending", 4, 0.6, "", ""])
    with open(os.path.join(root, "summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run", "status", "seed", "payload.mass_kg", "max_tension_N", "wall_time_s"])
        w.writerows(rows)


def main():
    binary, out = sys.argv[1], sys.argv[2]
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(os.path.join(out, "pages"))
    p = lambda name: os.path.join(out, name)  # noqa: E731
    slung(binary, "run", "sec6-position", "--set", "plant=kane", "--t-final", "12",
          "--out", p("run.h5"))
    slung(binary, "compare", "hover-perturbed", "--t-final", "1", "--out", p("compare.h5"))
    slung(binary, "run", "hover-perturbed", "--set", "plant=simbody", "--t-final", "1.5",
          "--set", "disturbance.gust_force_N=[0.0, 0.0, -60.0]",
          "--set", "disturbance.gust_on_s=0.2", "--set", "disturbance.gust_off_s=0.4",
          "--out", p("slack.h5"))
    killed_run(binary, p("killed.h5"))
    with open(p("not_hdf5.h5"), "w") as f:
        f.write("not an HDF5 file\n")
    with h5py.File(p("not_slung.h5"), "w") as f:
        f["x"] = np.arange(3.0)
    campaign(binary, p("campaign"))
    pages = {"run": "run.h5", "compare": "compare.h5", "slack": "slack.h5",
             "partial": "killed.h5.partial"}
    for page, source in pages.items():
        slung(binary, "view", p(source), "-o", p(f"pages/{page}.html"))
    slung(binary, "view", p("campaign"), "--color-by", "payload.mass_kg",
          "-o", p("pages/campaign.html"))
    print(f"fixtures in {out}")


if __name__ == "__main__":
    main()
