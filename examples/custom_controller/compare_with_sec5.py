"""Compares the path-following error of runs of the same scenario:
    /usr/bin/python3 compare_with_sec5.py sec5.h5 pd-lift.h5 [--windows 10-30,48-58]
For each time window (s) and file it prints the mean and max of the payload
path error |e_p| (m) logged in /controller/position_error."""
import argparse

import h5py
import numpy as np

parser = argparse.ArgumentParser()
parser.add_argument("files", nargs="+")
parser.add_argument("--windows", default="0-100,10-30,48-58,60-68,68-73,90-100",
                    help="comma-separated time windows a-b, s")
args = parser.parse_args()
windows = [tuple(float(x) for x in w.split("-")) for w in args.windows.split(",")]

runs = []
for path in args.files:
    with h5py.File(path, "r") as f:
        t = f["controller/t"][()]
        e_p = np.linalg.norm(f["controller/position_error"][()], axis=1)
        runs.append((f"{path} ({f.attrs['experiment']}, {f.attrs['status']})", t, e_p))

print("mean / max |e_p| in m per window")
print(f"{'window s':<12}" + "".join(f"{name:>36}" for name, _, _ in runs))
for a, b in windows:
    cells = []
    for _, t, e_p in runs:
        w = (t > a) & (t <= b)
        cells.append(f"{e_p[w].mean():.3f} / {e_p[w].max():.3f}" if w.any() else "-")
    print(f"{f'{a:g}-{b:g}':<12}" + "".join(f"{c:>36}" for c in cells))
