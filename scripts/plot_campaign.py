#!/usr/bin/python3
"""Plots and summarizes a campaign from DIR/summary.h5 (`slung campaign summarize DIR`).

usage: /usr/bin/python3 scripts/plot_campaign.py DIR [--out FIGDIR] [--pair KEY]

Writes into FIGDIR (default DIR/figures):
  histograms.png      histogram of each metric over the ok runs
  metrics_vs_keys.png each metric against each varied key (arrays: their norm);
                      failed / invalid runs are marked at the bottom in red
  success.png         status counts, and the success rate against each varied key
  pair_<KEY>.png      with --pair KEY (a grid key, e.g. plant): the distribution of
                      each metric's difference between the key's first and second
                      value over the samples they share
Prints the success rate, the quantiles of each metric, the failures grouped by
cause with their times, and with --pair the quantiles of the differences.
"""
import argparse
import collections
import os
import re
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import slung  # noqa: E402
from slung._files import check_regular_file, reading  # noqa: E402

FIXED = {"run", "status", "message", "seed"}
# The metrics drawn against the keys (all metrics get a histogram).
MAIN = ["mean_path_error_last5s_L1_m", "mean_path_error_last5s_L2_m", "mean_path_error_last5s_run_m",
        "max_path_error_arc_m", "max_path_error_sinusoids_m", "max_path_error_gust_m",
        "max_path_error_after_P3_m",
        "final_delta_T_error_N", "min_tension_N", "max_cable_tip_m", "time_saturated_s"]
COST = {"rhs_evaluations", "steps", "wall_time_s"}


def text_lines(ds):
    v = ds[()]
    v = v.decode() if isinstance(v, bytes) else str(v)
    return v.split("\n")[:-1]


def load(path):
    """summary.h5's columns; a file that is not one raises NotASlungFile naming it."""
    check_regular_file(path, "a campaign summary")  # before opening: a FIFO would block
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise slung.NotASlungFile(f"'{path}' is not a campaign summary: it cannot be opened "
                                  f"as HDF5 ({e})") from None
    numeric, texts, units = {}, {}, {}
    with f, reading(path, "a column"):
        n = int(f.attrs["runs"])
        for name in f:
            ds = f[name]
            if ds.dtype.kind == "f":
                numeric[name] = ds[()]
                u = ds.attrs.get("units", "")
                units[name] = u.decode() if isinstance(u, bytes) else str(u)
            else:
                texts[name] = text_lines(ds)
    if len(texts.get("status", [])) != n or "message" not in texts:
        raise slung.NotASlungFile(f"'{path}' is not a campaign summary: it has no text columns "
                                  f"'status' (one line for each of its {n} runs) and 'message'")
    return n, numeric, texts, units


def varied_keys(numeric, texts, metric_names):
    """Varied keys -> x values per run (arrays: the norm of their elements)."""
    groups = collections.OrderedDict()
    for name in list(numeric) + list(texts):
        if name in FIXED or name in metric_names:
            continue
        base = re.sub(r"\[\d+\]$", "", name)
        groups.setdefault(base, []).append(name)
    keys = collections.OrderedDict()
    for base, cols in groups.items():
        if all(c in numeric for c in cols):
            # Trailing [i] orders an array's elements; a fleet's quadrotor[j].mass_kg has none.
            cols = sorted(cols, key=lambda c: int(m.group(1)) if (m := re.search(r"\[(\d+)\]$", c)) else 0)
            x = np.stack([numeric[c] for c in cols], 1)
            keys[base + (" (norm)" if len(cols) > 1 else "")] = np.linalg.norm(x, axis=1) if len(cols) > 1 else x[:, 0]
    return keys


def quantile_table(numeric, names, mask, units):
    print(f"{'metric':36s} {'units':6s} {'p5':>11s} {'p50':>11s} {'p95':>11s} {'max':>11s}")
    for m in names:
        v = numeric[m][mask]
        v = v[np.isfinite(v)]
        if v.size == 0:
            continue
        q = np.quantile(v, [0.05, 0.5, 0.95])
        print(f"{m:36s} {units.get(m, ''):6s} {q[0]:11.4g} {q[1]:11.4g} {q[2]:11.4g} {v.max():11.4g}")


def failures(status, messages):
    causes = collections.defaultdict(list)
    for s, msg in zip(status, messages):
        if s in ("failed", "invalid"):
            t = re.search(r"at t = ([0-9.eE+-]+) s", msg)
            flag = re.match(r"failed: (\S+)", msg)
            bare = re.sub(r"\s*\(raise [^()]*\)$", "", msg)  # drop a monitor's hint
            inner = re.search(r"\(([^()]*)\)\)?$", bare)  # the plant's reason, e.g. a cable past horizontal
            text = inner.group(1) if inner else re.sub(r"^failed: \S+:?\s*", "", bare)
            cause = (flag.group(1) + " " if flag else "") + re.sub(r"\s*at t = [0-9.eE+-]+ s", "", text)
            cause = re.sub(r"\d+\.?\d*(e[-+]?\d+)?", "#", cause)[:140]
            causes[(s, cause)].append(float(t.group(1)) if t else float("nan"))
    for (s, cause), times in sorted(causes.items(), key=lambda kv: -len(kv[1])):
        t = np.array(times)
        when = f"t = {np.nanmin(t):.2f}-{np.nanmax(t):.2f} s" if np.isfinite(t).any() else ""
        print(f"  {len(times):5d} {s}: {cause} {when}")


def grid(n):
    cols = int(np.ceil(np.sqrt(n)))
    return int(np.ceil(n / cols)), cols


def histogram_grid(values, names, units, color, bins, title, path):
    """One histogram per name (finite values only) on a grid, saved to path
    (none without names: an experiment that writes no metrics)."""
    if not names:
        print(f"no metrics: {os.path.basename(path)} not drawn")
        return
    r, c = grid(len(names))
    fig, axs = plt.subplots(r, c, figsize=(3.2 * c, 2.4 * r), squeeze=False)
    for ax, m in zip(axs.flat, names):
        v = values[m][np.isfinite(values[m])]
        ax.hist(v, bins=bins, color=color)
        ax.set_title(f"{m} ({units[m]})", fontsize=7)
        ax.tick_params(labelsize=6)
    for ax in list(axs.flat)[len(names):]:
        ax.axis("off")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("--out")
    ap.add_argument("--pair")
    a = ap.parse_args()
    out = a.out or os.path.join(a.dir, "figures")
    os.makedirs(out, exist_ok=True)
    n, numeric, texts, units = load(os.path.join(a.dir, "summary.h5"))
    status, messages = texts["status"], texts["message"]
    metric_names = [m for m in numeric if units.get(m)]  # metrics carry units; varied keys do not
    ok = np.array([s == "ok" for s in status])
    counts = collections.Counter(status)
    print(f"runs: {n}; " + ", ".join(f"{k}: {counts[k]}" for k in ("ok", "failed", "invalid", "missing")))
    done = np.array([s != "missing" for s in status])
    print(f"success rate: {ok.sum() / max(done.sum(), 1) * 100:.1f} % ({ok.sum()} of the {done.sum()} runs done)")
    if "wall_time_s" in numeric:
        w = numeric["wall_time_s"][np.isfinite(numeric["wall_time_s"])]
        print(f"simulation wall time per run: median {np.median(w):.3f} s, total {w.sum():.1f} s")
    quantile_table(numeric, [m for m in metric_names if m not in COST], ok, units)
    print("failures by cause:")
    failures(status, messages)

    hist = [m for m in metric_names if m not in COST] + [m for m in metric_names if m in COST]
    histogram_grid({m: numeric[m][ok] for m in hist}, hist, units, "C0", 40,
                   f"{os.path.basename(os.path.normpath(a.dir))}: metrics of the {ok.sum()} ok runs",
                   os.path.join(out, "histograms.png"))

    keys = varied_keys(numeric, texts, set(metric_names))
    main_metrics = [m for m in MAIN if m in numeric] or [m for m in metric_names if m not in COST][:8]
    if keys:
        fig, axs = plt.subplots(len(main_metrics), len(keys), figsize=(2.4 * len(keys), 1.9 * len(main_metrics)),
                                squeeze=False)
        for i, m in enumerate(main_metrics):
            for j, (k, x) in enumerate(keys.items()):
                ax = axs[i, j]
                ax.scatter(x[ok], numeric[m][ok], s=2, alpha=0.5)
                bad = ~ok & done & np.isfinite(x)
                if bad.any():
                    lo = np.nanmin(numeric[m][ok]) if ok.any() else 0.0
                    ax.scatter(x[bad], np.full(bad.sum(), lo), s=6, color="r", marker="x")
                ax.tick_params(labelsize=5)
                if i == len(main_metrics) - 1:
                    ax.set_xlabel(k, fontsize=6)
                if j == 0:
                    ax.set_ylabel(m.replace("_", " "), fontsize=5)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "metrics_vs_keys.png"), dpi=90)
        plt.close(fig)

    fig, axs = plt.subplots(1, 1 + len(keys), figsize=(2.6 * (1 + len(keys)), 2.4), squeeze=False)
    names = ["ok", "failed", "invalid", "missing"]
    axs[0, 0].bar(names, [counts[k] for k in names], color=["C2", "C3", "C1", "C7"])
    axs[0, 0].set_title(f"success {ok.sum() / max(done.sum(), 1) * 100:.1f} % of {done.sum()} runs", fontsize=8)
    axs[0, 0].tick_params(labelsize=6)
    for ax, (k, x) in zip(axs[0, 1:], keys.items()):
        edges = np.quantile(x, np.linspace(0, 1, 9))
        idx = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, 7)
        rate = [ok[(idx == b) & done].mean() * 100 if ((idx == b) & done).any() else np.nan for b in range(8)]
        ax.plot(0.5 * (edges[:-1] + edges[1:]), rate, "o-")
        ax.set_ylim(-5, 105)
        ax.set_xlabel(k, fontsize=6)
        ax.set_ylabel("success, %", fontsize=6)
        ax.tick_params(labelsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "success.png"), dpi=100)
    plt.close(fig)

    if a.pair:
        values = texts.get(a.pair)
        if values is None:
            raise SystemExit(f"--pair {a.pair}: no text column of that name in summary.h5")
        first, second = sorted(set(values), key=values.index)[:2]
        va, vb = np.array(values) == first, np.array(values) == second
        both = ok[va] & ok[vb]  # runs 2k and 2k + 1 share sample k
        diff_names = [m for m in metric_names if m not in COST]
        print(f"{first} - {second} over {both.sum()} samples where both are ok:")
        diffs = {m: numeric[m][va][both] - numeric[m][vb][both] for m in diff_names}
        quantile_table(diffs, diff_names, np.ones(both.sum(), bool), units)
        histogram_grid(diffs, diff_names, units, "C1", 30,
                       f"{first} - {second}, per sample ({both.sum()} samples)",
                       os.path.join(out, f"pair_{a.pair}.png"))
    print(f"figures: {out}")


if __name__ == "__main__":
    slung.exit_on_bad_input(main)
