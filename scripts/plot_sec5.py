#!/usr/bin/python3
"""Reproduces Figs. 3-6 of the paper's Sec. V from a `slung run sec5` HDF5 file.

usage: /usr/bin/python3 scripts/plot_sec5.py out/sec5.h5 out/sec5/

Fig. 3: 3-D payload trajectory and reference path, with SD ON/OFF (sinusoidal
        disturbances) and GD ON/OFF (gust) marks.
Fig. 4: (a) payload attitude snapshots (payload triangle, cables, quadrotors)
        at four times; (b) path error e_p.
Fig. 5: estimated effective disturbances next to their truths, and errors.
Fig. 6: (a) cable tip coordinates r_j; (b) lift f_j and torque magnitude.
Also prints the summary figures the table of docs/sec5.md quotes, from the run's /summary.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import slung  # noqa: E402


def read(run, path):
    return np.asarray(run[path])


def quat_to_R(q):
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    path, outdir = sys.argv[1], sys.argv[2]
    os.makedirs(outdir, exist_ok=True)
    f = slung.load(path)
    if f.attrs.get("experiment") != "sec5":
        print(f"plot_sec5.py: error: '{path}' is a '{f.attrs.get('experiment')}' run; it draws "
              "the file of `slung run sec5`", file=sys.stderr)
        sys.exit(65)
    status = f.status
    if status != "ok":
        print(f"warning: {path} has status '{status}'", file=sys.stderr)

    tp = read(f, "/plant/t")
    xp = read(f, "/plant/payload_position")
    qp = read(f, "/plant/payload_quaternion")
    quads = read(f, "/plant/quad_position")
    tips = read(f, "/plant/cable_tip")
    tc = read(f, "/controller/t")
    seg = read(f, "/controller/segment_index").reshape(-1)
    ep = read(f, "/controller/position_error")
    er = read(f, "/controller/attitude_error")
    lift = read(f, "/controller/thrust")
    torque = read(f, "/controller/torque")
    te = read(f, "/estimator/t")
    dT, dTt = read(f, "/estimator/delta_T_hat"), read(f, "/estimator/delta_T_true")
    dR, dRt = read(f, "/estimator/delta_R_hat"), read(f, "/estimator/delta_R_true")
    dP, dPt = read(f, "/estimator/delta_perp_hat"), read(f, "/estimator/delta_perp_true")
    euler = read(f, "/plant/payload_euler_deg") if "/plant/payload_euler_deg" in f else None
    n = quads.shape[1]
    c = f.config
    d = c["disturbance"]
    sd_on, sd_off = d["sinusoid_on_s"], d["sinusoid_off_s"]
    gd_on, gd_off = d["gust_on_s"], d["gust_off_s"]
    anchors = np.array([q["anchor_m"] for q in c["quadrotor"]])

    # Reference path for drawing: the segments of the [path] table.
    path_pts = []
    for s in c["path"]["segment"]:
        if s["type"] == "line":
            path_pts.append(("line", np.array(s["point_m"]), np.array(s["direction"]) / np.linalg.norm(s["direction"])))
        else:
            path_pts.append(("arc", np.array(s["point_m"]), s["radius_m"]))

    # ---- Fig. 3 -----------------------------------------------------------
    fig = plt.figure(figsize=(8, 6.5))
    ax = fig.add_subplot(111, projection="3d")
    ax.plot(xp[:, 0], xp[:, 1], -xp[:, 2], "b-", lw=1.5, label="payload $x_p$")
    for i, seg_def in enumerate(path_pts):
        if seg_def[0] == "line":
            p0, nrm = seg_def[1], seg_def[2]
            length = 60.0 if i + 1 == len(path_pts) else None
            if length is None:
                nxt = path_pts[i + 1]
                if nxt[0] == "arc":
                    # tangent point of the arc: projection of its centre on the line
                    length = float(np.dot(nxt[1] - p0, nrm))
                else:
                    length = float(np.dot(nxt[1] - p0, nrm))
            pts = np.array([p0, p0 + length * nrm])
        else:
            cen, rad = seg_def[1], seg_def[2]
            ang = np.linspace(-np.pi / 2, 0.0, 50)
            pts = np.stack([cen[0] + rad * np.cos(ang), cen[1] + rad * np.sin(ang), np.full_like(ang, cen[2])], 1)
        ax.plot(pts[:, 0], pts[:, 1], -pts[:, 2], "k--", lw=1, label="path" if i == 0 else None)
    for tm, lab, col in [(sd_on, "SD ON", "g"), (sd_off, "SD OFF", "g"), (gd_on, "GD ON", "r"), (gd_off, "GD OFF", "r")]:
        k = np.searchsorted(tp, tm)
        if 0 < k < len(tp):
            ax.scatter(xp[k, 0], xp[k, 1], -xp[k, 2], color=col, s=30)
            ax.text(xp[k, 0], xp[k, 1], -xp[k, 2] + 1.0, lab, color=col)
    ax.set_xlabel("x (N), m")
    ax.set_ylabel("y (E), m")
    ax.set_zlabel("altitude -z, m")
    ax.set_title("Fig. 3  Path following (Sec. V)")
    ax.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "fig3.png"), dpi=120)
    plt.close(fig)

    # ---- Fig. 4 -----------------------------------------------------------
    fig = plt.figure(figsize=(13, 8))
    snaps = [0.0, 30.0, 59.0, min(90.0, float(tp[-1]))]
    for i, tm in enumerate(snaps):
        k = min(int(np.searchsorted(tp, tm)), len(tp) - 1)
        ax = fig.add_subplot(2, 4, i + 1, projection="3d")
        R = quat_to_R(qp[k])
        a = xp[k] + (R @ anchors.T).T
        tri = np.vstack([a, a[:1]])
        ax.plot(tri[:, 0], tri[:, 1], -tri[:, 2], "b-", lw=2)
        ax.plot(*[[xp[k, 0], xp[k, 0] + R[0, 0]], [xp[k, 1], xp[k, 1] + R[1, 0]], [-xp[k, 2], -xp[k, 2] - R[2, 0]]],
                "g-", lw=1.5)  # payload x axis
        for j in range(n):
            ax.plot([a[j, 0], quads[k, j, 0]], [a[j, 1], quads[k, j, 1]], [-a[j, 2], -quads[k, j, 2]], "k-", lw=0.8)
            ax.scatter(quads[k, j, 0], quads[k, j, 1], -quads[k, j, 2], color="r", s=15)
        c0 = xp[k]
        ax.set_xlim(c0[0] - 1.5, c0[0] + 1.5)
        ax.set_ylim(c0[1] - 1.5, c0[1] + 1.5)
        ax.set_zlim(-c0[2] - 0.5, -c0[2] + 1.5)
        ax.set_title(f"t = {tp[k]:.0f} s", fontsize=9)
        ax.tick_params(labelsize=6)
    ax2 = fig.add_subplot(2, 2, 3)
    for i, lab in enumerate("xyz"):
        ax2.plot(tc, ep[:, i], label=f"$e_{{p,{lab}}}$")
    ax2.plot(tc, np.linalg.norm(ep, axis=1), "k", lw=0.8, label="$\\|e_p\\|$")
    ax2.set_ylabel("(b) path error $e_p$, m (F_I)")
    ax2.set_xlabel("t, s")
    ax2.legend(ncol=4, fontsize=8)
    ax3 = fig.add_subplot(2, 2, 4)
    if euler is not None:
        for i, lab in enumerate(["roll", "pitch", "yaw"]):
            ax3.plot(tp, euler[:, i], label=lab)
        ax3.set_ylabel("payload Euler ZYX, deg")
    ax3.set_xlabel("t, s")
    ax3.legend(fontsize=8)
    fig.suptitle("Fig. 4  (a) payload attitude snapshots (blue: payload, green: its x axis, red: quadrotors)")
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "fig4.png"), dpi=110)
    plt.close(fig)

    # ---- Fig. 5 -----------------------------------------------------------
    # Truths include the white noise (100 Hz), so they are drawn faint; the
    # errors are shown as 1 s moving averages, the estimators' bandwidth scale.
    def smooth(x, n=100):
        k = np.ones(n) / n
        return np.stack([np.convolve(x[:, i], k, mode="same") for i in range(x.shape[1])], 1)

    fig, axs = plt.subplots(3, 2, figsize=(12, 9), sharex=True)
    colors = ["C0", "C1", "C2"]
    for i, lab in enumerate("xyz"):
        axs[0, 0].plot(te, dTt[:, i], color=colors[i], lw=0.5, alpha=0.3)
        axs[1, 0].plot(te, dRt[:, i], color=colors[i], lw=0.5, alpha=0.3)
    for i, lab in enumerate("xyz"):
        axs[0, 0].plot(te, dT[:, i], color=colors[i], lw=1.5, label=f"$\\hat\\Delta_{{T,{lab}}}$")
        axs[1, 0].plot(te, dR[:, i], color=colors[i], lw=1.5, label=f"$\\hat\\Delta_{{R,{lab}}}$")
    eT, eR = smooth(dT - dTt), smooth(dR - dRt)
    for i, lab in enumerate("xyz"):
        axs[0, 1].plot(te, eT[:, i], color=colors[i], label=lab)
        axs[1, 1].plot(te, eR[:, i], color=colors[i], label=lab)
    for j in range(n):
        axs[2, 0].plot(te, np.linalg.norm(dPt[:, j], axis=1), color=f"C{j}", lw=0.5, alpha=0.3)
    for j in range(n):
        axs[2, 0].plot(te, np.linalg.norm(dP[:, j], axis=1), color=f"C{j}", lw=1.5,
                       label=f"$\\|\\hat\\Delta_{{\\perp{j+1}}}\\|$")
        axs[2, 1].plot(te, np.linalg.norm(smooth(dP[:, j] - dPt[:, j]), axis=1), color=f"C{j}", label=f"quad {j+1}")
    axs[0, 0].set_ylabel("$\\Delta_T$, N (F_I)")
    axs[1, 0].set_ylabel("$\\Delta_R$, N m (F_P)")
    axs[2, 0].set_ylabel("$\\|\\Delta_{\\perp j}\\|$, N")
    axs[0, 1].set_ylabel("error, N")
    axs[1, 1].set_ylabel("error, N m")
    axs[2, 1].set_ylabel("error norm, N")
    axs[0, 0].set_title("(a) estimates (bold) and true values incl. noise (faint)")
    axs[0, 1].set_title("(b) estimation errors (1 s moving average)")
    for a in axs.flat:
        a.legend(fontsize=7, ncol=3)
    axs[2, 0].set_xlabel("t, s")
    axs[2, 1].set_xlabel("t, s")
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "fig5.png"), dpi=110)
    plt.close(fig)

    # ---- Fig. 6 -----------------------------------------------------------
    fig, axs = plt.subplots(2, 2, figsize=(12, 7), sharex=True)
    for j in range(n):
        axs[0, 0].plot(tp, tips[:, j, 0], label=f"$r_{{{j+1},x}}$")
        axs[1, 0].plot(tp, tips[:, j, 1], label=f"$r_{{{j+1},y}}$")
        axs[0, 1].plot(tc, lift[:, j], label=f"$f_{j+1}$")
        axs[1, 1].plot(tc, np.linalg.norm(torque[:, j], axis=1), label=f"$\\|\\tau_{j+1}\\|$")
    axs[0, 0].set_ylabel("cable tip x, m")
    axs[1, 0].set_ylabel("cable tip y, m")
    axs[0, 1].set_ylabel("lift, N")
    axs[1, 1].set_ylabel("torque magnitude, N m")
    axs[1, 1].set_yscale("log")
    axs[0, 0].set_title("(a) cable tips $r_j$")
    axs[0, 1].set_title("(b) lift and torque")
    for a in axs.flat:
        a.legend(fontsize=8)
    axs[1, 0].set_xlabel("t, s")
    axs[1, 1].set_xlabel("t, s")
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "fig6.png"), dpi=120)
    plt.close(fig)

    # ---- summary: the run's own /summary metrics ---------------------------
    summary = f.summary
    switches = [summary[k] for k in ("switch_time_arc_s", "switch_time_L2_s", "switch_time_P3_s")]
    print(f"status: {status}")
    print(f"segment_switch_times_s: {', '.join(f'{s:.2f}' for s in switches if np.isfinite(s))}")
    for name in ("mean_path_error_last5s_L1_m", "mean_path_error_last5s_L2_m", "mean_path_error_last5s_run_m",
                 "max_path_error_arc_m", "max_path_error_gust_m", "final_delta_T_error_N",
                 "final_delta_R_error_Nm", "max_cable_tip_last10s_m", "max_torque_Nm"):
        print(f"{name}: {summary[name]:.4g}")

if __name__ == "__main__":
    slung.exit_on_bad_input(main)
