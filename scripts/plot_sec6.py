#!/usr/bin/python3
"""Draws the Sec. VI flight-test figures from `slung run sec6-*` HDF5 files.

usage: /usr/bin/python3 scripts/plot_sec6.py OUTDIR RUN.h5 [RUN.h5 ...]

For each run NAME (the file's `experiment` attribute) it writes
OUTDIR/NAME.png with four panels, as the paper's Figs. 6 and 8-11:
  (a) payload position x_p and the command x_t = x_p - e_p (F_I, NED);
  (b) payload roll, pitch, yaw and the yaw command psi_d;
  (c) estimated effective disturbances Delta_T_hat (F_I) and Delta_R_hat (F_P);
  (d) cable tip coordinates r_j (F_I x, y) and |Delta_perp_j_hat|.
It prints, per run, the figures docs/sec6.md quotes: the step's peak and
overshoot, the 2 % settling time after the step, the mean errors over the
last 5 s and the mean Delta_T_hat over the last 5 s.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import slung  # noqa: E402


def summarize(f, name):
    """The figures of docs/sec6.md, from the run's own /summary metrics."""
    m = f.summary
    row = {"run": name,
           "mean |e_p| last 5 s (m)": m["mean_path_error_last5s_m"],
           "mean |e_r| last 5 s": m["mean_attitude_error_last5s"],
           "mean Delta_T_hat last 5 s (N)": [round(m[f"mean_delta_T_hat_last5s_{a}_N"], 4) for a in "xyz"],
           "mean |Delta_R_hat| last 5 s (N m)": m["mean_delta_R_hat_norm_last5s_Nm"]}
    if "attitude" in name:
        row["yaw overshoot (%)"] = m["yaw_overshoot_pct"]
        row["yaw 2% settling after step (s)"] = m["yaw_settling_after_step_s"]
    else:
        row["x overshoot (%)"] = m["x_overshoot_pct"]
        row["x 2% settling after step (s)"] = m["x_settling_after_step_s"]
    return row


def plot(path, outdir):
    f = slung.load(path)
    name = f.attrs.get("experiment")
    if not str(name).startswith("sec6-"):
        print(f"plot_sec6.py: error: '{path}' is a '{name}' run; it draws the files of "
              "`slung run sec6-*`", file=sys.stderr)
        sys.exit(65)
    status = f.status
    if status != "ok":
        print(f"warning: {path} has status '{status}'", file=sys.stderr)
    tp = f.time("plant")
    xp = f["/plant/payload_position"]
    euler = f["/plant/payload_euler_deg"]
    tip = f["/plant/cable_tip"]
    tc = f.time("controller")
    ep = f["/controller/position_error"]
    yaw_cmd_deg = np.degrees(f["/controller/payload_yaw_command"].reshape(-1))
    te = f.time("estimator")
    dT = f["/estimator/delta_T_hat"]
    dR = f["/estimator/delta_R_hat"]
    dP = f["/estimator/delta_perp_hat"]
    # x_t from the controller's own e_p = x_p - x_t, sampled where it was computed.
    xp_at_c = np.column_stack([np.interp(tc, tp, xp[:, i]) for i in range(3)])
    xt = xp_at_c - ep
    yaw_cmd_at_p = np.interp(tp, tc, yaw_cmd_deg)

    fig, ax = plt.subplots(2, 2, figsize=(12, 8))
    for i, (axis, color) in enumerate(zip("xyz", "rgb")):
        ax[0, 0].plot(tp, xp[:, i], color, label=f"{axis}_p")
        ax[0, 0].plot(tc, xt[:, i], color + "--", label=f"{axis}_t")
    ax[0, 0].set(xlabel="t (s)", ylabel="m (F_I, NED)", title="(a) payload position and command")
    ax[0, 0].legend(ncol=3, fontsize=8)
    for i, (label, color) in enumerate(zip(("roll", "pitch", "yaw"), "rgb")):
        ax[0, 1].plot(tp, euler[:, i], color, label=label)
    ax[0, 1].plot(tp, yaw_cmd_at_p, "b--", label="yaw command")
    ax[0, 1].set(xlabel="t (s)", ylabel="deg", title="(b) payload attitude (ZYX)")
    ax[0, 1].legend(fontsize=8)
    for i, axis in enumerate("xyz"):
        ax[1, 0].plot(te, dT[:, i], label=f"Delta_T,{axis} (N, F_I)")
        ax[1, 0].plot(te, dR[:, i], "--", label=f"Delta_R,{axis} (N m, F_P)")
    ax[1, 0].set(xlabel="t (s)", title="(c) estimated effective disturbances")
    ax[1, 0].legend(ncol=2, fontsize=8)
    for j in range(tip.shape[1]):
        ax[1, 1].plot(tp, tip[:, j, 0], label=f"r_{j + 1},x")
        ax[1, 1].plot(tp, tip[:, j, 1], "--", label=f"r_{j + 1},y")
        ax[1, 1].plot(te, np.linalg.norm(dP[:, j, :], axis=1), ":", label=f"|Delta_perp,{j + 1}| (N)")
    ax[1, 1].set(xlabel="t (s)", ylabel="m / N", title="(d) cable tips and quad disturbances")
    ax[1, 1].legend(ncol=3, fontsize=7)
    fig.suptitle(f"{name} ({status})")
    fig.tight_layout()
    out = os.path.join(outdir, f"{name}.png")
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return summarize(f, name), out


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    outdir = sys.argv[1]
    os.makedirs(outdir, exist_ok=True)
    for path in sys.argv[2:]:
        row, out = plot(path, outdir)
        print(out)
        for key, value in row.items():
            print(f"  {key}: {value}")


if __name__ == "__main__":
    slung.exit_on_bad_input(main)
