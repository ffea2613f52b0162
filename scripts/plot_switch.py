#!/usr/bin/python3
"""The slack-and-catch transient at a path switch, from `slung run sec5` files.

usage: /usr/bin/python3 scripts/plot_switch.py OUT.png RUN.h5 [RUN.h5 ...]
           [--before S] [--after S] [--label TEXT]...

For each run (Kane or Simbody, logged in full) it prints the numbers of
docs/switch-robustness.md: the last segment switch (P3 in sec5) and the
reference step there (v_d and psi_d), the virtual force and the thrust, the
tilt limit's activity per quad, each cable's first slack instant, its least
signed tension and largest tip radius, the peak tension and the run's status.
The figure has one column per run: |e_p| and |e_v|, the thrust f_j with the
tilt-saturated intervals, the cable tension (signed on Kane: < 0 means a real
rope would be slack) and |r_j|/l_j (1: the cable horizontal), from
BEFORE s before the switch to AFTER s after it (default 1 and 4).
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import slung  # noqa: E402


def intervals(t, flag):
    """[(start, end)] of the runs of flag != 0 on the time axis t."""
    out, start = [], None
    for k, on in enumerate(flag != 0):
        if on and start is None:
            start = t[k]
        if not on and start is not None:
            out.append((start, t[k]))
            start = None
    if start is not None:
        out.append((start, t[-1]))
    return out


def load(path):
    run = slung.load(path)
    d = {"path": path, "status": run.status}
    tc = run["controller/t"]
    seg = run["controller/segment_index"].reshape(-1)
    switches = np.nonzero(np.diff(seg) != 0)[0]
    if len(switches) == 0:
        sys.exit(f"{path}: no segment switch in /controller/segment_index")
    k = switches[-1] + 1
    d["t_switch"], d["k_switch"] = tc[k], k
    d["tc"], d["ep"], d["ev"] = tc, run["controller/position_error"], run["controller/velocity_error"]
    d["fv"], d["thrust"] = run["controller/virtual_force"], run["controller/thrust"]
    d["psi"] = run["controller/payload_yaw_command"].reshape(-1)
    ta = run["attitude_tracker/t"]
    d["ta"], d["tilt"] = ta, run["attitude_tracker/tilt_saturated"]
    d["tp"] = run["plant/t"]
    tension = "plant/cable_tension_signed"
    d["signed"] = tension in run
    d["tension"] = run[tension] if d["signed"] else run["plant/cable_tension"]
    d["taut"] = run["plant/cable_taut"]
    d["tip"] = np.linalg.norm(run["plant/cable_tip"], axis=2)
    d["vp"] = run["plant/payload_velocity"]
    cfg = run.config
    d["l"] = [q["cable_length_m"] for q in cfg["quadrotor"]]
    d["max_tilt_deg"] = cfg["attitude"]["max_tilt_deg"]
    d["guard"] = cfg["controller"].get("switch_guard", "none")
    d["plant"] = cfg["plant"]
    return d


def report(d):
    k, ts = d["k_switch"], d["t_switch"]
    tc, tp = d["tc"], d["tp"]
    vd_before = d["vp"][np.searchsorted(tp, tc[k - 1])] - d["ev"][k - 1]
    vd_after = d["vp"][np.searchsorted(tp, tc[k])] - d["ev"][k]
    n = d["fv"].shape[1]
    print(f"== {d['path']}  plant {d['plant']}, switch_guard {d['guard']}, status: {d['status']}")
    print(f"switch at t = {ts:.2f} s; v_d {np.round(vd_before, 3)} -> {np.round(vd_after, 3)} m/s "
          f"(step {np.linalg.norm(vd_after - vd_before):.2f} m/s); psi_d "
          f"{np.degrees(d['psi'][k - 1]):.0f} -> {np.degrees(d['psi'][k]):.0f} deg; "
          f"|e_v| {np.linalg.norm(d['ev'][k - 1]):.2f} -> {np.linalg.norm(d['ev'][k]):.2f} m/s")
    after = tc >= ts
    fvn = np.linalg.norm(d["fv"], axis=2)
    print(f"|f_v,j| just before: {np.round(fvn[k - 1], 1)} N, at the switch: {np.round(fvn[k], 1)} N, "
          f"max after: {np.round(fvn[after].max(axis=0), 1)} N; max thrust f_j after: "
          f"{np.round(d['thrust'][after].max(axis=0), 1)} N")
    ta = d["ta"]
    for j in range(n):
        iv = [(a, b) for a, b in intervals(ta, d["tilt"][:, j]) if b >= ts - 0.1]
        total = sum(b - a for a, b in iv)
        first = f"first {iv[0][0] - ts:+.2f} s" if iv else "never"
        print(f"  quad {j + 1}: tilt limit {d['max_tilt_deg']:.0f} deg active {total:.2f} s after the "
              f"switch ({first}, {len(iv)} episodes)")
    win = tp >= ts
    for j in range(n):
        tj = d["tension"][win, j]
        slack = (tj < 0) if d["signed"] else (d["taut"][win, j] == 0)
        first = f"{tp[win][np.argmax(slack)] - ts:+.2f} s" if slack.any() else "never"
        print(f"  cable {j + 1}: first slack {first}; min tension {tj.min():.1f} N; max tension "
              f"{tj.max():.1f} N; max |r_j| {d['tip'][win, j].max():.3f} m (l = {d['l'][j]:.3f} m)")
    print(f"run ends at t = {tp[-1]:.2f} s ({tp[-1] - ts:+.2f} s after the switch); max |e_p| after "
          f"the switch {np.linalg.norm(d['ep'][after], axis=1).max():.2f} m")


def plot(ds, labels, out, before, after):
    fig, axes = plt.subplots(4, len(ds), figsize=(5.2 * len(ds), 10), sharex="col", squeeze=False)
    for c, (d, label) in enumerate(zip(ds, labels)):
        ts = d["t_switch"]
        tc, tp, ta = d["tc"] - ts, d["tp"] - ts, d["ta"] - ts
        wc, wp = (tc >= -before) & (tc <= after), (tp >= -before) & (tp <= after)
        ax = axes[0, c]
        ax.plot(tc[wc], np.linalg.norm(d["ep"][wc], axis=1), label="|e_p| (m)")
        ax.plot(tc[wc], np.linalg.norm(d["ev"][wc], axis=1), label="|e_v| (m/s)")
        ax.set_title(f"{label}\n{d['status'][:60]}", fontsize=9)
        ax.legend(fontsize=8)
        ax = axes[1, c]
        n = d["thrust"].shape[1]
        for j in range(n):
            line, = ax.plot(tc[wc], d["thrust"][wc, j], label=f"f_{j + 1}")
            for a, b in intervals(ta, d["tilt"][:, j]):  # ta is already relative to the switch
                if b >= -before and a <= after:
                    ax.axvspan(max(a, -before), min(b, after), ymin=j / n, ymax=(j + 1) / n,
                               color=line.get_color(), alpha=0.5, lw=0)
        ax.set_ylabel("thrust f_j (N)\nshaded: tilt limit")
        ax.legend(fontsize=7, ncol=2)
        ax = axes[2, c]
        for j in range(n):
            ax.plot(tp[wp], d["tension"][wp, j], label=f"cable {j + 1}")
        ax.axhline(0, color="k", lw=0.5)
        ax.set_yscale("symlog", linthresh=10)
        ax.set_ylim(-300, 3000)
        ax.set_ylabel("signed tension (N)" if d["signed"] else "tension (N)")
        ax.legend(fontsize=7, ncol=2)
        ax = axes[3, c]
        for j in range(n):
            ax.plot(tp[wp], d["tip"][wp, j] / d["l"][j], label=f"|r_{j + 1}|/l_{j + 1}")
        ax.axhline(1.0, color="k", ls="--", lw=0.8, label="horizontal")
        ax.set_ylim(0, 1.05)
        ax.set_ylabel("cable tip |r_j| / l_j")
        ax.set_xlabel("t - t_switch (s)")
        ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=90)
    os.replace(tmp, out)
    print(f"wrote {out}")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out")
    p.add_argument("runs", nargs="+")
    p.add_argument("--before", type=float, default=1.0)
    p.add_argument("--after", type=float, default=4.0)
    p.add_argument("--label", action="append", default=[])
    a = p.parse_args()
    ds = [load(r) for r in a.runs]
    for d in ds:
        report(d)
    labels = a.label + [os.path.basename(r) for r in a.runs[len(a.label):]]
    plot(ds, labels, a.out, a.before, a.after)


if __name__ == "__main__":
    main()
