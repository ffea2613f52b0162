#!/usr/bin/python3
"""Draws and tabulates the Sec. VI ablation run by scripts/sec6-ablation.

usage: /usr/bin/python3 scripts/plot_ablation.py RUN_DIR FIGURE.png

RUN_DIR holds variants.txt (lines `name|setting`) and NAME.sec6-attitude.h5,
NAME.sec6-position.h5 per variant. From the true payload state (/plant):
  - test B: max over t >= 10 s of the x/y distance of x_p from x_t = (0, 0);
  - test A: the 2 % settling time of x_p,x after the 0.9 m step at 10 s (the
    last exit from |x_p,x - 0.6| <= 18 mm), and its change from `ideal`.
A run that did not finish (status not "ok") is reported as diverging, with
the first time a cable went slack. Prints the Markdown table of docs/sec6.md
(ranked by the B deviation) and writes a
figure: (a) the B x/y deviation over time per variant, (b) the max
deviations (log scale), (c) the A settling-time changes.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import slung  # noqa: E402

STEP_S = 10.0


def load(path):
    with slung.load(path) as f:
        return f.time("plant"), f["plant/payload_position"], f.status


def divergence(path):
    """None for a finished run; else (first time a cable is slack, last time)."""
    with slung.load(path) as f:
        if f.status == "ok":
            return None
        t = f.time("plant")
        slack = np.where(np.min(f["plant/cable_taut"], axis=1) < 0.5)[0]
    return (float(t[slack[0]]) if slack.size else float("nan"), float(t[-1]))


def xy_deviation(path):
    t, x, status = load(path)
    d = np.linalg.norm(x[:, :2], axis=1)
    after = d[t >= STEP_S]
    return t, d, float(np.max(after)) if after.size else float("nan"), status


def settling_time(path):
    t, x, status = load(path)
    outside = np.where((t >= STEP_S) & (np.abs(x[:, 0] - 0.6) > 0.02 * 0.9))[0]
    if outside.size == 0:
        return 0.0, status
    if outside[-1] + 1 >= t.size:
        return float("nan"), status
    return float(t[outside[-1] + 1] - STEP_S), status


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    run_dir, figure = sys.argv[1], sys.argv[2]
    variants_path = os.path.join(run_dir, "variants.txt")
    with open(variants_path) as f:
        variants = [line.rstrip("\n").split("|", 1) for line in f if line.strip()]
    bad = next((v for v in variants if len(v) != 2), None)
    if bad is not None or "ideal" not in [v[0] for v in variants]:
        problem = f"the line '{bad[0]}' is not 'name|setting'" if bad else "no variant is 'ideal'"
        print(f"plot_ablation.py: error: '{variants_path}': {problem}", file=sys.stderr)
        sys.exit(65)
    rows = []
    fig, ax = plt.subplots(1, 3, figsize=(16, 5))
    for name, setting in variants:
        t, d, max_d, status_b = xy_deviation(os.path.join(run_dir, f"{name}.sec6-attitude.h5"))
        path_a = os.path.join(run_dir, f"{name}.sec6-position.h5")
        ts, status_a = settling_time(path_a)
        div_b = divergence(os.path.join(run_dir, f"{name}.sec6-attitude.h5"))
        div_a = divergence(path_a)
        for status in (status_b, status_a):
            if status != "ok":
                print(f"warning: {name}: status '{status}'", file=sys.stderr)
        rows.append({"name": name, "setting": setting, "max_d": max_d, "ts": ts,
                     "div_b": div_b, "div_a": div_a})
        keep = t <= (div_b[0] if div_b else t[-1])
        ax[0].semilogy(t[keep], np.maximum(d[keep], 1e-9), label=name + (" (diverges)" if div_b else ""))
    ideal_ts = next(r["ts"] for r in rows if r["name"] == "ideal")
    for r in rows:
        r["dts"] = r["ts"] - ideal_ts
    ax[0].axhline(0.3, color="k", ls="--", label="paper, B: 0.3 m")
    ax[0].axvline(STEP_S, color="grey", ls=":")
    ax[0].set(xlabel="t (s)", ylabel="|x_p,xy - x_t,xy| (m)", title="(a) test B: payload x/y deviation")
    ax[0].legend(fontsize=7, ncol=2)
    stable = [r for r in rows if not r["div_b"]]
    ax[1].barh([r["name"] for r in stable], [max(r["max_d"], 1e-9) for r in stable], log=True)
    ax[1].axvline(0.3, color="k", ls="--")
    ax[1].set(xlabel="max x/y deviation after the step (m)", title="(b) test B (diverging runs left out)")
    settled = [r for r in rows if not r["div_a"]]
    ax[2].barh([r["name"] for r in settled], [r["dts"] for r in settled])
    ax[2].set(xlabel="change in 2 % settling time (s)", title=f"(c) test A (ideal: {ideal_ts:.1f} s)")
    for a in ax[1:]:
        a.invert_yaxis()
    fig.tight_layout()
    os.makedirs(os.path.dirname(figure) or ".", exist_ok=True)
    fig.savefig(figure, dpi=110)
    print(figure)
    print("| effect | setting | max x/y deviation in B | change in settling time in A |")
    print("|---|---|---|---|")
    def diverged(div):
        return f"diverges: a cable goes slack at t = {div[0]:.1f} s (run stopped at {div[1]:.1f} s)"

    for r in sorted(rows, key=lambda r: (r["div_b"] is not None, -r["max_d"])):
        dev = diverged(r["div_b"]) if r["div_b"] else f"{r['max_d'] * 1000:.3g} mm"
        dts = diverged(r["div_a"]) if r["div_a"] else f"{r['dts']:+.2f} s"
        if r["name"] == "ideal":
            dts = f"(settles {r['ts']:.1f} s after the step)"
        print(f"| {r['name']} | {r['setting']} | {dev} | {dts} |")


if __name__ == "__main__":
    slung.exit_on_bad_input(main)
