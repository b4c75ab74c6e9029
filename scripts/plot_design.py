#!/usr/bin/env python3
"""Pictures of a `ruio_design design --report=FILE.md` report, drawn from its data folder.

  plot_design.py FILE_data [--prefix FILE]

Reads what design --report writes into FILE_data/ (src/tools/design_report.h):
  grid.csv      every grid point: lambda_f, lambda_j, tau_j, margin t, feasible,
                f_indefinite, implied, rank (1 = best under the criterion), chosen
  mc_runs.csv   the chosen point's Monte Carlo trials (both observers' indices, resets)
  run.csv       one sampled noisy run of the chosen design (the columns of simulate --csv)
  summary.json  criterion, trials, the chosen point, the run's x(0), rate, sigma, V_floor
and writes (PREFIX defaults to FILE_data without "_data"):
  PREFIX_map.png  the grid as a map: one panel per tau_j, lambda_f across, lambda_j up;
                  infeasible / feasible with F definite / ranked (coloured by rank), chosen: star
  PREFIX_mc.png   histograms of ||e||2, T_s, steady RMS and resets per run, R-UIO against C-UIO
  PREFIX_run.png  the noisy run: truth, R-UIO and C-UIO estimates, reset instants, and
                  max_i V_i against the reset floor V_floor (log axis)
A missing data file is an error naming it (exit 2); the design tool turns it into a warning.
"""
import argparse
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_run  # noqa: E402  (CSV reading and the figure style of the run plots)
from plot_run import np, plt  # noqa: E402  (matplotlib with the Agg backend)
from matplotlib.colors import BoundaryNorm, ListedColormap  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

INFEASIBLE = "#d4d4d4"
DEFINITE = "#c6dbef"
RUIO, CUIO = "tab:blue", "tab:orange"


def fail(message):
    print(f"plot_design.py: error: {message}", file=sys.stderr)
    sys.exit(2)


def read_table(path):
    """Rows of a CSV with a header, as dicts of floats (an empty field is None)."""
    if not os.path.exists(path):
        fail(f"{path} does not exist (written by `ruio_design design --report`)")
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    if not rows:
        fail(f"{path} has no rows")
    return [{k: (float(v) if v not in ("", None) else None) for k, v in row.items()} for row in rows]


def read_summary(path):
    if not os.path.exists(path):
        fail(f"{path} does not exist (written by `ruio_design design --report`)")
    with open(path) as handle:
        return json.load(handle)


def plot_map(grid, summary, path):
    # The axes from the CSV itself: the same text gives the same float (the JSON's grid
    # values, e.g. 0.30000000000000004, would not match the CSV's 0.3).
    lf, lj, tj = (sorted({r[k] for r in grid}) for k in ("lambda_f", "lambda_j", "tau_j"))
    ranks = [r["rank"] for r in grid if r["rank"]]
    worst = int(max(ranks)) if ranks else 1
    # Ranks as discrete colours when few, a continuous scale otherwise; 1 = best = brightest.
    cmap = plt.get_cmap("viridis_r", worst) if worst <= 12 else plt.get_cmap("viridis_r")
    norm = BoundaryNorm(np.arange(0.5, worst + 1.5), cmap.N) if worst <= 12 else plt.Normalize(1, worst)
    cols = min(5, len(tj))
    rows_n = int(math.ceil(len(tj) / cols))
    # Layout in inches: square cells, panel titles between rows, the colour bar on the right.
    cell = 0.28 if max(len(lf), len(lj)) > 6 else 0.5
    w, h = max(1.0, cell * len(lf)), max(1.0, cell * len(lj))
    gap_w, gap_h = 0.2, 0.45
    left, right, top, bottom = 0.7, 1.2, 0.95, 1.25
    panels_w = cols * w + (cols - 1) * gap_w
    fig_w = max(7.5, left + panels_w + right)
    left = right = (fig_w - panels_w) / 2 + 0.1  # centred when the title sets the width
    right -= 0.2
    fig_h = top + rows_n * h + (rows_n - 1) * gap_h + bottom
    fig, axes = plt.subplots(rows_n, cols, figsize=(fig_w, fig_h), squeeze=False, sharex=True, sharey=True)
    fig.subplots_adjust(left=left / fig_w, right=1 - right / fig_w, bottom=bottom / fig_h, top=1 - top / fig_h,
                        wspace=gap_w / w, hspace=gap_h / h)
    background = ListedColormap([INFEASIBLE, DEFINITE])
    index = {(r["lambda_f"], r["lambda_j"], r["tau_j"]): r for r in grid}
    annotate = len(lf) * len(lj) <= 36
    image = None
    for k, tau in enumerate(tj):
        ax = axes[k // cols][k % cols]
        kind = np.full((len(lj), len(lf)), np.nan)
        rank = np.full((len(lj), len(lf)), np.nan)
        feasible = 0
        for i, f in enumerate(lf):
            for j, l in enumerate(lj):
                r = index.get((f, l, tau))
                if r is None:
                    continue
                kind[j, i] = 1.0 if r["feasible"] else 0.0
                feasible += int(r["feasible"])
                if r["rank"]:
                    rank[j, i] = r["rank"]
                if r["implied"]:
                    ax.add_patch(plt.Rectangle((i - 0.5, j - 0.5), 1, 1, fill=False, hatch="///",
                                               edgecolor="#a0a0a0", lw=0))
                if annotate and r["rank"] and not r["chosen"]:
                    ax.text(i, j, f"{int(r['rank'])}", ha="center", va="center", fontsize=7,
                            color="white" if r["rank"] > 0.6 * worst else "black")
                if r["chosen"]:
                    ax.plot(i, j, marker="*", ms=14, mfc="red", mec="white", mew=1.0, zorder=5)
        ax.imshow(kind, origin="lower", cmap=background, vmin=0, vmax=1, aspect="auto", zorder=0)
        image = ax.imshow(rank, origin="lower", cmap=cmap, norm=norm, aspect="auto", zorder=1)
        ax.set_xticks(range(len(lf)))
        ax.set_xticklabels([f"{v:g}" for v in lf], fontsize=7, rotation=90 if len(lf) > 6 else 0)
        ax.set_yticks(range(len(lj)))
        ax.set_yticklabels([f"{v:g}" for v in lj], fontsize=7)
        ax.set_xticks(np.arange(-0.5, len(lf)), minor=True)
        ax.set_yticks(np.arange(-0.5, len(lj)), minor=True)
        ax.grid(which="minor", color="white", lw=0.6)
        ax.tick_params(which="minor", length=0)
        ax.tick_params(labelbottom=k + cols >= len(tj))  # the lowest panel of each column
        ax.set_title(f"$\\tau_j$ = {tau:g}  ({feasible} feasible)", fontsize=9)
        if k % cols == 0:
            ax.set_ylabel("$\\lambda_j$")
        if k + cols >= len(tj):
            ax.set_xlabel("$\\lambda_f$")
    for k in range(len(tj), rows_n * cols):
        axes[k // cols][k % cols].axis("off")
    chosen = summary.get("chosen", {})
    g = summary.get("grid", {})
    fig.suptitle(f"Theorem 1 over the grid: {g.get('feasible', '?')} of {g.get('points', len(grid))} points "
                 f"feasible, {g.get('indefinite', '?')} with F indefinite ranked by Monte Carlo\n"
                 f"(criterion {summary.get('criterion', '?')}, {summary.get('trials', '?')} trials); chosen (star): "
                 f"$\\lambda_f$ = {chosen.get('lambda_f', math.nan):g}, $\\lambda_j$ = "
                 f"{chosen.get('lambda_j', math.nan):g}, $\\tau_j$ = {chosen.get('tau_j', math.nan):g}",
                 fontsize=10, y=1 - 0.12 / fig_h, va="top")
    handles = [Patch(color=INFEASIBLE, label="infeasible"),
               Patch(facecolor=INFEASIBLE, edgecolor="#a0a0a0", hatch="///",
                     label="infeasible, implied (a smaller $\\lambda_f$ failed)"),
               Patch(color=DEFINITE, label="feasible, F definite (no jump sector)"),
               Line2D([], [], marker="*", ls="", ms=12, mfc="red", mec="white", label="chosen")]
    fig.legend(handles=handles, loc="lower center", ncol=2 if fig_w < 11 else 4, fontsize=8, frameon=False,
               bbox_to_anchor=(0.5, 0.02 / fig_h))
    if ranks:
        grid_h = rows_n * h + (rows_n - 1) * gap_h
        bar_ax = fig.add_axes([1 - (right - 0.25) / fig_w, (bottom + 0.1 * grid_h) / fig_h,
                               0.15 / fig_w, 0.8 * grid_h / fig_h])
        bar = fig.colorbar(image, cax=bar_ax)
        bar.set_label("Monte Carlo rank (1 = best)", fontsize=8)
        bar.ax.invert_yaxis()
        bar.set_ticks(range(1, worst + 1) if worst <= 12 else [1] + list(range(10, worst + 1, 10)))
        bar.ax.tick_params(labelsize=7)
    fig.savefig(path, dpi=100)
    plt.close(fig)


def histogram(ax, base, reset, title, unit):
    values = [v for v in list(base) + list(reset) if math.isfinite(v)]
    if not values:
        ax.text(0.5, 0.5, "not available", ha="center", va="center", transform=ax.transAxes)
        ax.set_title(title)
        return
    lo, hi = min(values), max(values)
    flat = hi - lo <= 1e-9 * max(abs(hi), 1.0)  # every run the same: one bar, centred
    bins = np.linspace(lo - 0.5, lo + 0.5, 31) if flat else np.linspace(lo, hi, 31)
    for data, colour, name in ((base, CUIO, "C-UIO"), (reset, RUIO, "R-UIO")):
        data = np.array([v for v in data if math.isfinite(v)])
        ax.hist(data, bins=bins, color=colour, alpha=0.55, label=f"{name} (mean {data.mean():.3g})")
        ax.axvline(data.mean(), color=colour, lw=1.2, ls="--")
    if flat:
        ax.text(0.5, 0.6, f"every run: {hi:.4g}", ha="center", transform=ax.transAxes, fontsize=9)
    ax.ticklabel_format(axis="x", useOffset=False)
    ax.set_title(title)
    ax.set_xlabel(unit)
    ax.set_ylabel("runs")
    ax.legend(fontsize=8)


def plot_mc(runs, summary, path):
    col = {k: np.array([r[k] if r[k] is not None else math.nan for r in runs]) for k in runs[0]}
    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    histogram(axes[0][0], col["l2_baseline"], col["l2_reset"], "$\\Vert e\\Vert_2$ per run", "$\\Vert e\\Vert_2$")
    histogram(axes[0][1], col["ts_baseline"], col["ts_reset"], "2 % settling time $T_s$", "s")
    ax = axes[1][0]
    if np.isfinite(col["steady_rms_reset"]).any():
        transient = summary.get("monte_carlo", {}).get("transient", 0)
        histogram(ax, col["steady_rms_baseline"], col["steady_rms_reset"],
                  f"steady RMS of $\\Vert e\\Vert$ (t > {transient:g} s)", "RMS $\\Vert e\\Vert$")
    else:
        ax.text(0.5, 0.5, "no steady RMS: the Monte Carlo ran the exact,\nnoise-free path "
                "(set sample_rate / noise_sigma\nin the plant for the sampled one)",
                ha="center", va="center", transform=ax.transAxes, fontsize=9)
        ax.set_title("steady RMS of $\\Vert e\\Vert$")
        ax.set_xticks([])
        ax.set_yticks([])
    ax = axes[1][1]
    resets = col["resets"]
    lo, hi = resets.min(), resets.max()
    # One bin per count when few; else 30 bins over the R-UIO's range (the C-UIO's 0 would
    # stretch the axis when every run resets thousands of times).
    edges = np.arange(-0.5, max(hi, 1) + 1.5) if hi <= 60 else np.linspace(lo, hi + 1, 31)
    ax.hist(resets, bins=edges, color=RUIO, alpha=0.75, label=f"R-UIO (mean {resets.mean():.3g})")
    if hi <= 60:
        ax.axvline(0, color=CUIO, lw=2, label="C-UIO (never resets)")
    else:
        ax.plot([], [], " ", label="C-UIO: 0 (never resets)")
    ax.set_title("resets per run")
    ax.set_xlabel("resets")
    ax.set_ylabel("runs")
    ax.legend(fontsize=8)
    c = summary.get("chosen", {})
    mc = c.get("monte_carlo", {})
    fig.suptitle(f"Monte Carlo of the chosen point ($\\lambda_f$={c.get('lambda_f', 0):g}, "
                 f"$\\lambda_j$={c.get('lambda_j', 0):g}, $\\tau_j$={c.get('tau_j', 0):g}), {len(runs)} trials: "
                 f"$\\Vert e\\Vert_2$ improved > 1 % in {mc.get('l2_improved_share', math.nan):.1f} %, "
                 f"$T_s$ in {mc.get('ts_improved_share', math.nan):.1f} %", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    fig.savefig(path, dpi=100)
    plt.close(fig)


def mark_reset_instants(ax, times):
    """plot_run's dotted line per reset when few, else a rug of ticks along the bottom."""
    if len(times) <= 20:
        plot_run.mark_resets(ax, type("Run", (), {"resets": [{"t": t} for t in times]}))
    else:
        ax.plot(times, [0.0] * len(times), "|", color="tab:red", ms=6, mew=0.4, alpha=0.6,
                transform=ax.get_xaxis_transform(), label=f"resets ({len(times)})", clip_on=False)


def plot_noisy_run(run, info, path):
    n = run.x.shape[1]
    fig, axes = plt.subplots(n + 1, 1, figsize=(9, 2.0 * (n + 1) + 0.6), sharex=True)
    times = info.get("reset_times", [])  # the sampled CSV has no double rows at resets
    for i in range(n):
        ax = axes[i]
        ax.plot(run.t, run.x[:, i], "k", lw=1.6, label="plant $x$")
        ax.plot(run.t, run.x_hat[:, i], RUIO, lw=1.1, label="R-UIO $\\hat x$")
        ax.plot(run.t, run.x_base[:, i], CUIO, lw=1.1, ls="--", label="C-UIO $\\hat x$")
        mark_reset_instants(ax, times)
        ax.set_ylabel(f"$x_{i + 1}$")
    axes[0].legend(loc="upper right", fontsize=8, ncol=4)
    ax = axes[n]
    vmax = np.nanmax(run.V, axis=1)
    ax.plot(run.t, vmax, RUIO, lw=1.2, label="$\\max_i V(e_{v_i})$")
    floor = info.get("v_floor", 0.0)
    if floor > 0:
        ax.axhline(floor, color="tab:red", lw=1.2, label=f"$V_{{floor}}$ = {floor:.3g}")
    else:
        ax.plot([], [], " ", label="$V_{floor}$ = 0 (no noise: no floor)")
    mark_reset_instants(ax, times)
    ax.set_yscale("log")
    # Twelve decades below the start (or three below the floor): without noise V decays
    # to rounding level, which would squeeze the transient into a corner.
    positive = vmax[vmax > 0]
    if len(positive):
        low = max(positive.min(), positive.max() * 1e-12)
        if floor > 0:
            low = min(low, floor * 1e-3)
        ax.set_ylim(bottom=low)
    ax.set_ylabel("$V = e^TPe$")
    ax.set_xlabel("t (s)")
    ax.legend(loc="upper right", fontsize=8)
    x0 = ", ".join(f"{v:g}" for v in info.get("x0", []))
    source = "this report's default" if info.get("defaulted") else "the plant's"
    fig.suptitle(f"chosen design, one sampled run: x(0) = ({x0}), {info.get('sample_rate', 0):g} Hz, "
                 f"noise $\\sigma$ = {info.get('noise_sigma', 0):g} ({source}), "
                 f"{len(times)} resets", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(path, dpi=100)
    plt.close(fig)


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    parser.add_argument("data", help="the FILE_data folder of `ruio_design design --report=FILE.md`")
    parser.add_argument("--prefix", help="write PREFIX_map.png, PREFIX_mc.png, PREFIX_run.png "
                                         "(default: DATA without its _data suffix)")
    return parser.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    if not os.path.isdir(args.data):
        fail(f"{args.data} is not a folder")
    data = args.data.rstrip("/")
    prefix = args.prefix or (data[:-len("_data")] if data.endswith("_data") else os.path.join(data, "design"))
    summary = read_summary(os.path.join(data, "summary.json"))
    written = []
    plot_map(read_table(os.path.join(data, "grid.csv")), summary, prefix + "_map.png")
    written.append(prefix + "_map.png")
    plot_mc(read_table(os.path.join(data, "mc_runs.csv")), summary, prefix + "_mc.png")
    written.append(prefix + "_mc.png")
    run_csv = os.path.join(data, "run.csv")
    if not os.path.exists(run_csv) or "run" not in summary:
        fail(f"{run_csv} or the run in summary.json is missing (the noisy run failed: see the report)")
    plot_noisy_run(plot_run.read_csv(run_csv), summary["run"], prefix + "_run.png")
    written.append(prefix + "_run.png")
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
