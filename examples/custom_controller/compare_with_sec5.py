"""Compares the path-following errors of runs of the same scenario:
    /usr/bin/python3 compare_with_sec5.py out/sec5.h5 out/pd-lift.h5 [--after 20]
Prints, per file, the payload path error |e_p| (m) and attitude error |e_r|
logged in /controller, over the whole run and after --after seconds."""
import argparse

import h5py
import numpy as np

parser = argparse.ArgumentParser()
parser.add_argument("files", nargs="+")
parser.add_argument("--after", type=float, default=20.0, help="start of the settled window, s")
args = parser.parse_args()

late = f"t > {args.after:g} s"
print(f"{'file':<24} {'experiment':<10} {'t_end s':>8} {'max |e_p| m':>12} | {late}: "
      f"{'mean |e_p| m':>12} {'max |e_p| m':>12} {'max |e_r|':>10}")
for path in args.files:
    with h5py.File(path, "r") as f:
        t = f["controller/t"][()]
        e_p = np.linalg.norm(f["controller/path_error"][()], axis=1)
        e_r = np.linalg.norm(f["controller/attitude_error"][()], axis=1)
        w = t > args.after
        stats = (e_p[w].mean(), e_p[w].max(), e_r[w].max()) if w.any() else (np.nan,) * 3
        print(f"{path:<24} {f.attrs['experiment']:<10} {t[-1]:>8.1f} {e_p.max():>12.3f} | "
              f"{'':{len(late) + 1}} {stats[0]:>12.3f} {stats[1]:>12.3f} {stats[2]:>10.4f}")
