#!/usr/bin/python3
"""Paired statistics of a sec5-switch-guard campaign (run 2i: guard "none", run 2i + 1: the
same sample with "blend"), from the run files that exist: a sample counts once both of its
runs are finished, so a campaign still running or stopped early gives its first pairs.

usage: /usr/bin/python3 scripts/switch_guard_stats.py out/sec5-switch-guard

Prints per guard: the sample count, ok / failed, each failure's message, and the p50 / p95 /
max of the /summary metrics the docs quote (the tracking before P3, the peak after it, the
last 5 s and the tension), then the p95 ratio blend / none of the pre-P3 metrics.
"""
import glob
import os
import sys

import numpy as np

from run_files import read_finished

METRICS = ["max_path_error_arc_m", "mean_path_error_last5s_L1_m", "mean_path_error_last5s_L2_m",
           "max_path_error_sinusoids_m", "max_path_error_after_P3_m", "mean_path_error_last5s_run_m",
           "max_tension_N", "min_tension_N", "time_slack_s", "max_cable_tip_m"]
PRE_P3 = ["max_path_error_arc_m", "mean_path_error_last5s_L2_m", "mean_path_error_last5s_L1_m"]


def read(path):
    """(status, {metric: value}, guard) of a finished run, or None."""
    run = read_finished(path)
    if run is None:
        return None
    status, config, summary = run
    return status, {k: v for k, v in summary.items() if k in METRICS}, config["controller"]["switch_guard"]


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    runs = os.path.join(sys.argv[1], "runs")
    files = {int(os.path.basename(p)[:5]): p for p in glob.glob(os.path.join(runs, "[0-9]" * 5 + ".h5"))}
    rows = {"none": [], "blend": []}
    for i in sorted(k for k in files if k % 2 == 0):
        a, b = read(files[i]), read(files.get(i + 1, ""))
        if a is None or b is None:
            continue
        assert a[2] == "none" and b[2] == "blend", (i, a[2], b[2])
        rows["none"].append((i // 2,) + a[:2])
        rows["blend"].append((i // 2,) + b[:2])
    n = len(rows["none"])
    print(f"{n} samples with both runs finished (of {sys.argv[1]})")
    p95 = {}
    for guard, rs in rows.items():
        ok = [r for r in rs if r[1] == "ok"]
        print(f"\n== switch_guard = {guard}: {len(ok)} ok, {n - len(ok)} failed")
        for sample, status, _ in rs:
            if status != "ok":
                print(f"  sample {sample}: {status[:110]}")
        print(f"  {'metric (ok runs)':34s} {'p50':>10s} {'p95':>10s} {'max':>10s}")
        for m in METRICS:
            v = np.array([r[2][m] for r in ok if m in r[2]])
            if len(v):
                q = np.percentile(v, [50, 95])
                p95[(guard, m)] = q[1]
                print(f"  {m:34s} {q[0]:10.4g} {q[1]:10.4g} {v.max():10.4g}")
    print("\np95 blend / none before P3 (the docs' bound: within 10 %):")
    for m in PRE_P3:
        if ("none", m) in p95 and ("blend", m) in p95:
            print(f"  {m:34s} {p95[('blend', m)] / p95[('none', m)]:.4f}")


if __name__ == "__main__":
    main()
