#!/usr/bin/env python3
"""Figures and a summary of an R-UIO run, from a rosbag of the node or the CSV of
`ruio_design simulate --csv`.

  rosrun reset_uio plot_run.py RUN.bag|RUN.csv -o DIR [--observer observer.yaml]
         [--plane 1,2] [--summary-json FILE]

Writes into DIR (the paper's figures, from the real run):
  states_errors.png  states and estimates (truth, R-UIO, C-UIO) and the errors per state,
                     reset instants marked                        (Figure sts-reset-law-max)
  error_plane.png    vertex error trajectories and the true error in an error
                     plane, with the jump sector e'Fe <= 0 shaded (Figures Sec_err_traj_max,
                     bound-traj); F comes from --observer (without it no sector is drawn)
  lyapunov.png       V_i(e_vi) per vertex with the jumps            (Figure lyap_max)
  rse.png            root square error ||e(t)|| of both observers   (Figure RSE_max)
  fdi.png            when the run has them (doc/fdi.md): the unknown input estimate v_hat
                     against the true v, and ||r|| of the residual r = y - C x_hat against
                     the detector's threshold, the fault alarm shaded
and prints a summary table: resets (t, law, max V before -> after), ||e||_2 and the 2 %
settling time of R-UIO and C-UIO, and the improvement in percent.
The Kalman baselines (doc/kalman.md) are drawn and summarised beside them when the run has
them: the CSV columns x_hat_kf_1.. and x_hat_gdm_1.. (`simulate --sample-rate`), or the
node's ~kalman_estimate and ~gdm_estimate topics in the bag; so are the sampled-data R-UIO
and its C-UIO of a second node, /reset_uio_sampled (paper_example.launch sampled:=true).

The CSV columns are those of doc/design.md, "CSV files": t, x_1.., x_hat_1.., x_hat_baseline_1..,
e_1.., V_1.., s_1.., e_v<j>_<i> (the older names x1, xhat1, ev1_1 are read too), and the
certified intervals x_lower_*, x_upper_* (R-UIO), x_lower_baseline_*, x_upper_baseline_*
(C-UIO) when present, shaded behind the states; v_hat_1.., v_1.., residual_1.., fault for fdi.png.
From a bag: the intervals are the estimates' x_lower/x_upper, the vertex errors the
~lyapunov messages' e_v (error_plane.png then draws them as from a CSV), v_hat
~unknown_input_estimate against /plant_sim/unknown_input, r ~residual, the alarm ~fault.
"""
import argparse
import csv
import json
import math
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

BAG_TOPICS = {
    "truth": "/plant_sim/true_state",
    "estimate": "/reset_uio/estimate",
    "baseline": "/reset_uio/baseline_estimate",
    "kalman": "/reset_uio/kalman_estimate",
    "gdm": "/reset_uio/gdm_estimate",
    "sampled": "/reset_uio_sampled/estimate",            # paper_example.launch sampled:=true
    "sampled_baseline": "/reset_uio_sampled/baseline_estimate",
    "resets": "/reset_uio/reset_events",
    "lyapunov": "/reset_uio/lyapunov",
    "design": "/reset_uio/design",
    "v": "/plant_sim/unknown_input",
    "v_hat": "/reset_uio/unknown_input_estimate",
    "residual": "/reset_uio/residual",
    "fault": "/reset_uio/fault",
}


class RunData:
    """Time series of one run, all on the estimate's time base (seconds from the start)."""

    def __init__(self):
        self.t = np.zeros(0)
        self.x = self.x_hat = self.x_base = None   # (T, n)
        self.kalman = {}                           # "kalman"/"gdm" -> (T, n), when the run has them
        self.vertices = None                       # (T, Nv, n) or None
        self.bounds = {}                           # "reset"/"baseline" -> (lower, upper), (T, n) each
        self.V = None                              # (T_V, Nv)
        self.t_V = None
        self.resets = []                           # dicts: t, law, V_before, V_after
        self.law = None
        self.v = self.v_hat = self.residual = None  # (T, m), (T, m), (T, p): fdi.png
        self.threshold = self.fault = None          # (T,) each


def fail(message):
    print(f"plot_run.py: error: {message}", file=sys.stderr)
    sys.exit(2)


# Names `ruio_design simulate --csv` wrote before the x_1, x_hat_1, e_v1_1 convention (doc/design.md, CSV files).
LEGACY_COLUMNS = [(re.compile(r"^xhat_baseline(\d+)$"), r"x_hat_baseline_\1"), (re.compile(r"^xhat(\d+)$"), r"x_hat_\1"),
                  (re.compile(r"^ev(\d+)_(\d+)$"), r"e_v\1_\2"), (re.compile(r"^([xeVs])(\d+)$"), r"\1_\2")]


# The Kalman baselines' columns of `simulate --sample-rate --csv` and their labels.
KALMAN_COLUMNS = {"kalman": "x_hat_kf_", "gdm": "x_hat_gdm_"}
KALMAN_LABELS = {"kalman": ("augmented KF", "tab:green"), "gdm": ("Gillijns-De Moor", "tab:purple"),
                 "sampled": ("sampled R-UIO", "tab:brown"), "sampled_baseline": ("sampled C-UIO", "tab:gray")}
# The other estimators a bag may carry beside the R-UIO: the Kalman baselines and a second
# reset_uio_node on the discrete design (its R-UIO and its C-UIO).
BAG_EXTRAS = ("kalman", "gdm", "sampled", "sampled_baseline")


def column_name(name):
    for pattern, replacement in LEGACY_COLUMNS:
        if pattern.match(name):
            return pattern.sub(replacement, name)
    return name


def read_csv(path):
    with open(path, newline="") as handle:
        rows = list(csv.reader(handle))
    if len(rows) < 3 or rows[0][0] != "t":
        fail(f"{path} is not a `ruio_design simulate --csv` file (no 't' header or no rows)")
    header = [column_name(h) for h in rows[0]]
    col = {name: i for i, name in enumerate(header)}
    if "x_1" not in col:
        fail(f"{path} has no true state x_1.. (a `ruio_design replay --csv` file has none): "
             "plot the CSV of `ruio_design simulate --csv` or a bag of the node")
    values = np.array([[float(v) for v in r] for r in rows[1:]])
    n = sum(1 for h in header if re.fullmatch(r"x_\d+", h))
    nv = sum(1 for h in header if re.fullmatch(r"V_\d+", h))

    def block(prefix, count=n):
        return values[:, [col[f"{prefix}{i}"] for i in range(1, count + 1)]]

    run = RunData()
    run.t = values[:, 0]
    run.x, run.x_hat, run.x_base = block("x_"), block("x_hat_"), block("x_hat_baseline_")
    run.V = block("V_", nv)
    run.t_V = run.t
    for key, prefix in KALMAN_COLUMNS.items():
        if f"{prefix}1" in col:
            run.kalman[key] = block(prefix)
    for key, suffix in (("reset", ""), ("baseline", "baseline_")):  # the certified intervals (exact path)
        if f"x_lower_{suffix}1" in col:
            run.bounds[key] = (block(f"x_lower_{suffix}"), block(f"x_upper_{suffix}"))
    if "e_v1_1" in col:
        run.vertices = np.stack([block(f"e_v{j}_") for j in range(1, nv + 1)], axis=1)
    for attr, prefix in (("v", "v_"), ("v_hat", "v_hat_"), ("residual", "residual_")):
        count = sum(1 for h in header if re.fullmatch(prefix + r"\d+", h))
        if count:
            setattr(run, attr, block(prefix, count))
    for attr, name in (("fault", "fault"), ("threshold", "residual_threshold")):
        if name in col:
            setattr(run, attr, values[:, col[name]])
    for k in range(1, len(run.t)):  # a reset is written as two rows with the same t
        if run.t[k] == run.t[k - 1]:
            run.resets.append({"t": run.t[k], "law": None,
                               "V_before": run.V[k - 1].tolist(), "V_after": run.V[k].tolist()})
    return run


def stamp(msg):
    return msg.header.stamp.to_sec()


def read_bag(path):
    try:
        import rosbag  # noqa: WPS433 (only needed for bags)
    except ImportError:
        fail("reading a bag needs python3-rosbag (apt-get install python3-rosbag)")
    series = {key: [] for key in BAG_TOPICS}
    topic_to_key = {topic: key for key, topic in BAG_TOPICS.items()}
    with rosbag.Bag(path) as bag:
        present = set(bag.get_type_and_topic_info().topics)
        missing = [BAG_TOPICS[k] for k in ("truth", "estimate", "baseline") if BAG_TOPICS[k] not in present]
        if missing:
            fail(f"{path} lacks the topics {', '.join(missing)} (record with paper_example.launch record:=true)")
        for topic, msg, _ in bag.read_messages(topics=list(topic_to_key)):
            series[topic_to_key[topic]].append(msg)
    if not series["estimate"]:
        fail(f"{path} has no messages on {BAG_TOPICS['estimate']}")
    truth = {round(stamp(m), 6): np.array(m.data) for m in series["truth"]}
    base = {round(stamp(m), 6): np.array(m.x_hat) for m in series["baseline"]}
    filters = {key: {round(stamp(m), 6): np.array(m.x_hat) for m in series[key]}
               for key in BAG_EXTRAS if series[key]}
    rows = [(stamp(m), truth.get(round(stamp(m), 6)), np.array(m.x_hat), base.get(round(stamp(m), 6)))
            for m in series["estimate"]]
    rows = [r for r in rows if r[1] is not None and r[3] is not None
            and all(round(r[0], 6) in f for f in filters.values())]
    if len(rows) < 2:
        fail(f"{path}: estimates and {BAG_TOPICS['truth']} share no stamps (clock mismatch?)")
    t0 = rows[0][0]
    run = RunData()
    run.t = np.array([r[0] - t0 for r in rows])
    run.x = np.array([r[1] for r in rows])
    run.x_hat = np.array([r[2] for r in rows])
    run.x_base = np.array([r[3] for r in rows])
    for key, by_stamp in filters.items():
        run.kalman[key] = np.array([by_stamp[round(r[0], 6)] for r in rows])
    if series["lyapunov"]:
        run.t_V = np.array([stamp(m) - t0 for m in series["lyapunov"]])
        width = max(len(m.V) for m in series["lyapunov"])
        run.V = np.array([list(m.V) + [math.nan] * (width - len(m.V)) for m in series["lyapunov"]])
    for m in series["resets"]:
        run.resets.append({"t": stamp(m) - t0, "law": int(m.law),
                           "V_before": list(m.V_before), "V_after": list(m.V_after)})
    if series["design"]:
        run.law = int(series["design"][-1].law)
    read_bag_extras(run, series, [round(r[0], 6) for r in rows])
    return run


def on_rows(messages, keys, value):
    """value(msg) of the messages at the rows' stamps (the last one at or before each row)."""
    if not messages:
        return None
    stamps = np.array([stamp(m) for m in messages])
    values = [value(m) for m in messages]
    picked = []
    for key in keys:
        k = int(np.searchsorted(stamps, key + 1e-7, side="right")) - 1
        picked.append(values[max(k, 0)])
    return np.array(picked, dtype=float)


def read_bag_extras(run, series, keys):
    """The intervals, vertex errors, v_hat, residual and alarm of the node's newer messages."""
    by_stamp = {round(stamp(m), 6): m for m in series["estimate"]}
    base_by_stamp = {round(stamp(m), 6): m for m in series["baseline"]}
    n = run.x.shape[1]
    for key, table in (("reset", by_stamp), ("baseline", base_by_stamp)):
        msgs = [table.get(k) for k in keys]
        if all(m is not None and len(getattr(m, "x_lower", [])) == n for m in msgs):
            run.bounds[key] = (np.array([m.x_lower for m in msgs]), np.array([m.x_upper for m in msgs]))
    lyap = {round(stamp(m), 6): m for m in series["lyapunov"]}
    msgs = [lyap.get(k) for k in keys]
    if msgs and all(m is not None and len(getattr(m, "e_v", [])) > 0 for m in msgs):
        width = min(len(m.e_v) for m in msgs) // n  # a restart may change N_v: keep the common ones
        run.vertices = np.array([np.reshape(m.e_v[:width * n], (width, n)) for m in msgs])
    run.v = on_rows(series["v"], keys, lambda m: list(m.data))
    run.v_hat = on_rows(series["v_hat"], keys, lambda m: list(m.data))
    run.residual = on_rows(series["residual"], keys, lambda m: list(m.data))
    run.fault = on_rows(series["fault"], keys, lambda m: float(m.active))
    run.threshold = on_rows(series["fault"], keys, lambda m: m.threshold)


def settling_time(t, err_norm, threshold=0.02):
    """The last instant with ||e(t)|| > threshold (absolute 2 % band, doc/design.md §2.6)."""
    above = np.nonzero(err_norm > threshold)[0]
    if len(above) == 0:
        return 0.0
    k = above[-1]
    return float(t[min(k + 1, len(t) - 1)])


def l2_norm(t, err_norm):
    return float(math.sqrt(np.trapz(err_norm ** 2, t)))


def summarize(run):
    e_r = np.linalg.norm(run.x_hat - run.x, axis=1)
    e_b = np.linalg.norm(run.x_base - run.x, axis=1)
    out = {"duration": float(run.t[-1] - run.t[0]), "samples": int(len(run.t)),
           "reset": {"l2_norm": l2_norm(run.t, e_r), "settling_time": settling_time(run.t, e_r),
                     "reset_count": len(run.resets), "final_error": float(e_r[-1])},
           "baseline": {"l2_norm": l2_norm(run.t, e_b), "settling_time": settling_time(run.t, e_b),
                        "final_error": float(e_b[-1])},
           "resets": run.resets}
    for key, x_hat in run.kalman.items():
        e = np.linalg.norm(x_hat - run.x, axis=1)
        out[key] = {"l2_norm": l2_norm(run.t, e), "settling_time": settling_time(run.t, e),
                    "final_error": float(e[-1])}
    for key in ("l2_norm", "settling_time"):
        base = out["baseline"][key]
        out[f"{key}_improvement_percent"] = 100.0 * (base - out["reset"][key]) / base if base > 0 else 0.0
    return out


def print_summary(summary, out=sys.stdout):
    r, b = summary["reset"], summary["baseline"]
    print(f"run: {summary['duration']:.2f} s, {summary['samples']} estimates, "
          f"{r['reset_count']} resets", file=out)
    if summary["resets"]:
        print("  k      t (s)  law   max V before -> after", file=out)
        for k, rec in enumerate(summary["resets"][:15], start=1):
            law = rec["law"] if rec["law"] is not None else "-"
            print(f"  {k:<3} {rec['t']:8.3f}  {law!s:>3}   {max(rec['V_before']):10.4f} -> "
                  f"{max(rec['V_after']):10.4f}", file=out)
        if len(summary["resets"]) > 15:
            print(f"  ... {len(summary['resets']) - 15} more", file=out)
    print("                      C-UIO      R-UIO   improvement", file=out)
    print(f"  ||e||_2          {b['l2_norm']:9.4f}  {r['l2_norm']:9.4f}   "
          f"{summary['l2_norm_improvement_percent']:7.2f} %", file=out)
    print(f"  settling 2% (s)  {b['settling_time']:9.3f}  {r['settling_time']:9.3f}   "
          f"{summary['settling_time_improvement_percent']:7.2f} %", file=out)
    for key, (label, _) in KALMAN_LABELS.items():
        if key in summary:
            k = summary[key]
            print(f"  {label}: ||e||_2 {k['l2_norm']:.4f}, settling 2% {k['settling_time']:.3f} s, "
                  f"final ||e|| {k['final_error']:.4g}", file=out)


def mark_resets(ax, run):
    for k, rec in enumerate(run.resets):
        ax.axvline(rec["t"], color="tab:red", lw=0.6, ls=":", label="reset" if k == 0 else None)


def finish(fig, ax, path, xlabel, ylabel, title):
    """Labels a one-axes figure, adds its legend and writes it to path."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(loc="best", fontsize=8)
    save(fig, path)


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_states(run, path):
    n = run.x.shape[1]
    fig, axes = plt.subplots(n, 2, figsize=(11, 2.6 * n), sharex=True, squeeze=False)
    for i in range(n):
        ax = axes[i][0]
        for key, color, label in (("baseline", "tab:orange", "C-UIO interval"), ("reset", "tab:blue", "R-UIO interval")):
            if key in run.bounds:  # x ∈ x̂ − conv{e_vi}: certified on the exact path
                lower, upper = run.bounds[key]
                ax.fill_between(run.t, lower[:, i], upper[:, i], color=color, alpha=0.15, lw=0, label=label)
        ax.plot(run.t, run.x[:, i], "k", lw=1.6, label="plant $x$")
        ax.plot(run.t, run.x_hat[:, i], "tab:blue", lw=1.2, label="R-UIO $\\hat x$")
        ax.plot(run.t, run.x_base[:, i], "tab:orange", lw=1.2, ls="--", label="C-UIO $\\hat x$")
        for key, x_hat in run.kalman.items():
            label, color = KALMAN_LABELS[key]
            ax.plot(run.t, x_hat[:, i], color=color, lw=1.0, ls=":", label=f"{label} $\\hat x$")
        if run.bounds:  # the intervals start as wide as the box: scale to the signals
            lines = np.concatenate([run.x[:, i], run.x_hat[:, i], run.x_base[:, i]])
            pad = 0.1 * (lines.max() - lines.min()) + 1e-9
            ax.set_ylim(lines.min() - pad, lines.max() + pad)
        mark_resets(ax, run)
        ax.set_ylabel(f"$x_{i + 1}$")
        ax = axes[i][1]
        ax.plot(run.t, run.x_hat[:, i] - run.x[:, i], "tab:blue", lw=1.2, label="R-UIO")
        ax.plot(run.t, run.x_base[:, i] - run.x[:, i], "tab:orange", lw=1.2, ls="--", label="C-UIO")
        for key, x_hat in run.kalman.items():
            label, color = KALMAN_LABELS[key]
            ax.plot(run.t, x_hat[:, i] - run.x[:, i], color=color, lw=1.0, ls=":", label=label)
        mark_resets(ax, run)
        ax.set_ylabel(f"$e_{i + 1} = \\hat x_{i + 1} - x_{i + 1}$")
    axes[0][0].set_title("states and estimates")
    axes[0][1].set_title("estimation errors")
    axes[0][0].legend(loc="best", fontsize=8)
    axes[0][1].legend(loc="best", fontsize=8)
    for ax in axes[-1]:
        ax.set_xlabel("t (s)")
    save(fig, path)


def load_F(observer_path):
    if not observer_path:
        return None
    import yaml
    with open(observer_path) as handle:
        doc = yaml.safe_load(handle)
    try:
        return np.array(doc["reset"]["F"], dtype=float)
    except (KeyError, TypeError):
        fail(f"{observer_path} has no reset/F matrix")


def plot_error_plane(run, F, plane, path):
    i, j = plane
    fig, ax = plt.subplots(figsize=(6.5, 5.5))
    if run.vertices is not None:
        curves = [(run.vertices[:, v, :], f"vertex $e_{{v_{v + 1}}}$") for v in range(run.vertices.shape[1])]
    else:
        curves = []
    curves.append((run.x_hat - run.x, "true error $e$"))
    lo = min(c[0][:, [i, j]].min() for c in curves)
    hi = max(c[0][:, [i, j]].max() for c in curves)
    pad = 0.1 * (hi - lo + 1e-9)
    if F is not None:
        grid = np.linspace(lo - pad, hi + pad, 300)
        g1, g2 = np.meshgrid(grid, grid)
        q = F[i, i] * g1 ** 2 + 2 * F[i, j] * g1 * g2 + F[j, j] * g2 ** 2
        ax.contourf(g1, g2, q, levels=[q.min() - 1, 0], colors=["tab:red"], alpha=0.15)
        ax.contour(g1, g2, q, levels=[0], colors=["tab:red"], linewidths=1.0)
        ax.plot([], [], color="tab:red", alpha=0.4, lw=6,
                label=f"jump sector $e^TFe\\leq0$ (slice, other $e_k=0$)")
    for k, (curve, label) in enumerate(curves):
        style = "-" if label.startswith("vertex") else "k--"
        line, = ax.plot(curve[:, i], curve[:, j], style, lw=1.3, label=label)
        ax.plot(curve[0, i], curve[0, j], "*", color=line.get_color(), ms=10)
    finish(fig, ax, path, f"$e_{i + 1}$", f"$e_{j + 1}$",
           "error trajectories and the jump sector (start: star)")


def plot_lyapunov(run, path):
    fig, ax = plt.subplots(figsize=(7, 4))
    if run.V is not None and len(run.V):
        for v in range(run.V.shape[1]):
            ax.plot(run.t_V, run.V[:, v], lw=1.3, label=f"$V(e_{{v_{v + 1}}})$")
    mark_resets(ax, run)
    ax.set_yscale("log")
    finish(fig, ax, path, "t (s)", "$V = e^TPe$",
           "vertex Lyapunov values (jumps at resets)")


def plot_rse(run, path):
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(run.t, np.linalg.norm(run.x_hat - run.x, axis=1), "tab:blue", label="R-UIO")
    ax.plot(run.t, np.linalg.norm(run.x_base - run.x, axis=1), "tab:orange", ls="--", label="C-UIO")
    for key, x_hat in run.kalman.items():
        label, color = KALMAN_LABELS[key]
        ax.plot(run.t, np.linalg.norm(x_hat - run.x, axis=1), color=color, ls=":", label=label)
    ax.axhline(0.02, color="gray", lw=0.8, ls=":", label="2 % band (0.02)")
    mark_resets(ax, run)
    ax.set_yscale("log")
    finish(fig, ax, path, "t (s)", "$\\|e(t)\\|_2$",
           "root square error")


def plot_fdi(run, path):
    """v_hat against v, ||r|| against the threshold, the alarm shaded; False if the run has none."""
    if run.v_hat is None and run.residual is None:
        return False
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax = axes[0]
    if run.v_hat is not None:
        for i in range(run.v_hat.shape[1]):
            ax.plot(run.t, run.v_hat[:, i], lw=1.2, label=f"$\\hat v_{i + 1}$ (R-UIO)")
    if run.v is not None:
        for i in range(run.v.shape[1]):
            ax.plot(run.t, run.v[:, i], "k--", lw=1.0, label=f"$v_{i + 1}$ (true)")
    ax.set_ylabel("unknown input")
    ax.set_title("unknown input estimate and residual")
    ax.legend(loc="best", fontsize=8)
    ax = axes[1]
    if run.residual is not None:
        ax.plot(run.t, np.linalg.norm(run.residual, axis=1), "tab:blue", lw=1.2, label="$\\|r\\|$, $r = y - C\\hat x$")
    if run.threshold is not None:
        ax.plot(run.t, run.threshold, "tab:red", lw=1.0, ls="--", label="threshold")
    if run.fault is not None and np.any(run.fault > 0.5):
        ax.fill_between(run.t, 0, 1, where=run.fault > 0.5, color="tab:red", alpha=0.15,
                        transform=ax.get_xaxis_transform(), label="fault alarm")
    ax.set_yscale("log")
    finish(fig, ax, path, "t (s)", "$\\|r\\|$", "")
    return True


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    parser.add_argument("run", help="a .bag from reset_uio_node or a CSV of `ruio_design simulate --csv`")
    parser.add_argument("-o", "--output", required=True, help="folder for the PNG files")
    parser.add_argument("--observer", help="observer.yaml, for F (the jump sector)")
    parser.add_argument("--plane", default="1,2", help="error coordinates to draw, 1-based (default 1,2)")
    parser.add_argument("--summary-json", help="also write the summary as JSON here")
    return parser.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    if not os.path.exists(args.run):
        fail(f"{args.run} does not exist")
    run = read_bag(args.run) if args.run.endswith(".bag") else read_csv(args.run)
    try:
        plane = [int(v) - 1 for v in args.plane.split(",")]
    except ValueError:
        fail("--plane expects two 1-based indices, e.g. 1,2")
    if len(plane) != 2 or min(plane) < 0 or max(plane) >= run.x.shape[1]:
        fail(f"--plane must name two of the {run.x.shape[1]} error coordinates")
    os.makedirs(args.output, exist_ok=True)
    files = {name: os.path.join(args.output, name) for name in
             ("states_errors.png", "error_plane.png", "lyapunov.png", "rse.png")}
    plot_states(run, files["states_errors.png"])
    plot_error_plane(run, load_F(args.observer), plane, files["error_plane.png"])
    plot_lyapunov(run, files["lyapunov.png"])
    plot_rse(run, files["rse.png"])
    fdi = os.path.join(args.output, "fdi.png")
    if plot_fdi(run, fdi):
        files["fdi.png"] = fdi
    summary = summarize(run)
    print_summary(summary)
    if args.summary_json:
        with open(args.summary_json, "w") as handle:
            json.dump(summary, handle, indent=2)
    print("figures:")
    for path in files.values():
        print(f"  {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
