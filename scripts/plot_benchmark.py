#!/usr/bin/env python3
"""Pictures of a `ruio_design benchmark --report=FILE.md` report, one per plant.

  plot_benchmark.py FILE_data/cells.csv FILE

Reads the cells the benchmark writes (src/tools/benchmark_report.h): one row per plant,
unknown input v, noise sigma and estimator with the means over the trials of the transient
||e||2, its worst trial, the steady RMS of ||e||, the RMS error of v_hat (nan: no v_hat),
the resets per run and the CPU microseconds per sample. Writes FILE_<plant>.png: one column
per unknown input; rows transient ||e||2, steady RMS and (when an estimator gives one) the
v_hat error, against sigma (categorical: sigma = 0 has no place on a log axis), one line
per estimator, log y; a value below 1e-6 of its panel's largest is drawn at that floor
(a noise-free GDM reaches 1e-15, which would flatten the rest). A missing or empty file
is an error naming it (exit 2).
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import plt  # noqa: E402  (matplotlib with the Agg backend)

STYLE = {"C-UIO": ("tab:orange", "s"), "R-UIO": ("tab:blue", "o"),
         "sampled C-UIO": ("tab:brown", "D"), "sampled R-UIO": ("tab:purple", "P"),
         "augmented KF": ("tab:green", "^"), "GDM": ("tab:red", "v")}
FLOOR = 1e-6  # relative to a panel's largest value
ROWS = [("transient_l2", "transient ‖e‖₂"), ("steady_rms", "steady RMS ‖e‖"), ("v_hat_rms", "v̂ RMS error")]


def fail(message):
    print(f"plot_benchmark.py: error: {message}", file=sys.stderr)
    sys.exit(2)


def read_cells(path):
    if not os.path.exists(path):
        fail(f"{path} does not exist (written by `ruio_design benchmark --report`)")
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    if not rows:
        fail(f"{path} has no rows")
    for row in rows:
        for key in ("noise_sigma", "transient_l2", "transient_l2_max", "steady_rms", "v_hat_rms", "resets", "cpu_us"):
            row[key] = float(row[key])
    return rows


def ordered(values):
    seen = []
    for v in values:
        if v not in seen:
            seen.append(v)
    return seen


def plot_plant(rows, plant, path):
    signals = ordered(r["signal"] for r in rows)
    sigmas = sorted(ordered(r["noise_sigma"] for r in rows))
    estimators = ordered(r["estimator"] for r in rows)
    used = [(key, label) for key, label in ROWS
            if any(math.isfinite(r[key]) and r[key] > 0 for r in rows)]
    fig, axes = plt.subplots(len(used), len(signals), figsize=(3.2 * len(signals), 2.6 * len(used)),
                             squeeze=False, sharex=True)
    for j, signal in enumerate(signals):
        for i, (key, label) in enumerate(used):
            ax = axes[i][j]
            lines = []
            for est in estimators:
                color, marker = STYLE.get(est, (None, "x"))
                ys = []
                for s in sigmas:
                    match = [r[key] for r in rows if r["signal"] == signal and r["estimator"] == est
                             and r["noise_sigma"] == s]
                    ys.append(match[0] if match and math.isfinite(match[0]) and match[0] > 0 else math.nan)
                if all(math.isnan(y) for y in ys):
                    continue
                lines.append((est, ys, color, marker))
            top = max((y for _, ys, _, _ in lines for y in ys if not math.isnan(y)), default=1.0)
            floor = FLOOR * top
            for est, ys, color, marker in lines:
                ys = [max(y, floor) if not math.isnan(y) else y for y in ys]
                ax.plot(range(len(sigmas)), ys, marker=marker, color=color, label=est)
            ax.set_yscale("log")
            ax.grid(True, which="both", alpha=0.3)
            if i == 0:
                ax.set_title(f"v: {signal}")
            if j == 0:
                ax.set_ylabel(label)
            if i == len(used) - 1:
                ax.set_xticks(range(len(sigmas)))
                ax.set_xticklabels([f"{s:g}" for s in sigmas])
                ax.set_xlabel("noise σ")
    handles, labels = [], []
    for row in axes:
        for ax in row:
            for h, l in zip(*ax.get_legend_handles_labels()):
                if l not in labels:
                    handles.append(h)
                    labels.append(l)
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.965), ncol=len(labels), frameon=False)
    fig.suptitle(f"{plant}: means over the trials (values below 1e-6 of a panel's largest at that floor)",
                 y=0.995, fontsize=10, x=0.01, ha="left")
    fig.tight_layout(rect=(0, 0, 1, 0.92))  # room for the title and the legend above the panels
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cells", help="FILE_data/cells.csv")
    parser.add_argument("stem", help="FILE (the pictures are FILE_<plant>.png)")
    args = parser.parse_args(argv)
    rows = read_cells(args.cells)
    for plant in ordered(r["plant"] for r in rows):
        plot_plant([r for r in rows if r["plant"] == plant], plant, f"{args.stem}_{plant}.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
