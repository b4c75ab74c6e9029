#!/usr/bin/env bash
# Runs reset_uio's Google Benchmark binaries (called by `./scripts/ruio bench` after the build).
#   bench/run_benchmarks.sh [extra google-benchmark flags, e.g. --benchmark_filter=n:3/]
# Workspace: $RUIO_WS (default <repo>/build); binaries in $WS/devel/lib/reset_uio/bench_*.
# Prints each binary's table and writes bench/RESULTS.md: a machine line (nproc, CPU model,
# date), the raw table, and for bench_observer_step the per-step time of the core beside the
# bare-Eigen floor, their ratio and the heap allocations per step.
# Env: RUIO_BENCH_MIN_TIME (seconds per benchmark, default 0.2), RUIO_BENCH_REPS (default 3;
# the median is reported).
set -eo pipefail
export PATH="/usr/bin:/bin:${PATH}"
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
WS="${RUIO_WS:-$REPO/build}"
BIN_DIR="$WS/devel/lib/reset_uio"
MIN_TIME="${RUIO_BENCH_MIN_TIME:-0.2}"
REPS="${RUIO_BENCH_REPS:-3}"
RESULTS="$REPO/bench/RESULTS.md"
rel() { printf '%s' "${1#"$REPO"/}"; }   # a path as printed: from the repository root
OUT_DIR="$WS/bench_results"
mkdir -p "$OUT_DIR"

shopt -s nullglob
bins=("$BIN_DIR"/bench_*)
[ ${#bins[@]} -gt 0 ] || { echo "no benchmark binaries in $(rel "$BIN_DIR") (is libbenchmark-dev installed?)" >&2; exit 1; }

cpu="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
machine="nproc $(nproc), CPU: ${cpu:-unknown}, load average $(cut -d' ' -f1-3 /proc/loadavg), $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
echo "machine: $machine"

{
  echo "# reset_uio benchmark results"
  echo
  echo "Written by \`bench/run_benchmarks.sh\` (\`./scripts/ruio bench\`); measured, not edited by hand."
  echo
  echo "- machine: $machine"
  echo "- build: \`$(rel "$WS")\` (catkin, CMAKE_BUILD_TYPE=Release, unless noted)"
  echo "- each benchmark: min time ${MIN_TIME}s, $REPS repetitions, median shown"
  echo
} >"$RESULTS.tmp"

for bin in "${bins[@]}"; do
  name="$(basename "$bin")"
  json="$OUT_DIR/$name.json"
  echo "== $name"
  "$bin" --benchmark_min_time="$MIN_TIME" --benchmark_repetitions="$REPS" \
    --benchmark_report_aggregates_only=true --benchmark_out="$json" --benchmark_out_format=json "$@"
  python3 - "$json" "$name" >>"$RESULTS.tmp" <<'PY'
import json, re, sys
path, name = sys.argv[1], sys.argv[2]
med = {}
for b in json.load(open(path))["benchmarks"]:
    if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
        continue
    med[b.get("run_name", b["name"])] = b
def ns(b, key="cpu_time"):
    # CPU time: on a shared machine the wall time includes other processes' time slices.
    scale = {"ns": 1, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
    return b[key] * scale
def fmt(t):
    return f"{t/1e6:.2f} ms" if t >= 1e6 else f"{t/1e3:.2f} µs" if t >= 1e3 else f"{t:.0f} ns"
print(f"## {name}\n")
core = {k.split("/", 1)[1]: v for k, v in med.items() if k.startswith("BM_CoreStep/")}
floor = {k.split("/", 1)[1]: v for k, v in med.items() if k.startswith("BM_Floor/")}
parts = {k: v for k, v in med.items() if "AllocBreakdown" in k}
def table(intro, header, rows):
    print(intro + "\n")
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for r in rows:
        print("| " + " | ".join(r) + " |")
    print()
if core:
    print("Times are CPU time per step (median of the repetitions); wall time in brackets.\n")
    print("| n | vertices | core step | floor | ratio | core allocs/step | core bytes/step | floor allocs/step | law held |")
    print("|---|---|---|---|---|---|---|---|---|")
    for key, c in core.items():
        f = floor.get(key)
        m = dict(kv.split(":") for kv in key.split("/"))
        ratio = f"{ns(c)/ns(f):.1f}×" if f else "–"
        print(f"| {m['n']} | {m['Nv']} | {fmt(ns(c))} ({fmt(ns(c, 'real_time'))}) | "
              f"{fmt(ns(f)) + ' (' + fmt(ns(f, 'real_time')) + ')' if f else '–'} | {ratio} | "
              f"{c.get('allocs_per_step', float('nan')):.1f} | {c.get('bytes_per_step', float('nan')):.0f} | "
              f"{f.get('allocs_per_step', float('nan')) if f else float('nan'):.1f} | {c.get('law_holds', float('nan')):.2f} |")
    print()
if parts:
    table("Heap allocations per call (BM_CoreStepAllocBreakdown):",
          ["case", "ResetObserver::flow", "VertexSupervisor::flow", "decide (law false)", "decide (law true)"],
          [[k.split('/', 1)[1]] + [f"{b[c]:.1f}" for c in ("obs_flow_allocs", "sup_flow_allocs",
            "decide_allocs_law_false", "decide_allocs_law_true")] for k, b in parts.items()])
fte = {k: v for k, v in med.items() if k.startswith("BM_FlowToEvent/")}
if fte:
    table("flowToEvent(dt) + decide() + jump() if due (the node's and the simulator's supervisor step; "
          "heap allocations per call without / with a located event inside the step):",
          ["case", "time", "allocs, no event", "allocs, event", "share of steps with an event"],
          [[k.split('/', 1)[1], fmt(ns(b)), f"{b['allocs_no_event']:.1f}", f"{b['allocs_event']:.1f}",
            f"{b['event_share']:.4f}"] for k, b in fte.items()])
proc = med.get("BM_SampledEstimatorProcess")
if proc:
    print("SampledEstimator::process, the node's whole per-sample core path (paper example, 1 kHz stream): "
          f"{fmt(ns(proc))} CPU per sample, {proc['allocs_per_sample']:.1f} heap allocations per sample "
          f"(the step record's vectors), {proc['resets_per_sample']:.5f} resets per sample.\n")
located = {k: v for k, v in med.items() if k.startswith("BM_LocatedResets/")}
if located:
    table("Located resets (SampledEstimator::process on the paper example, 8 vertices, y = u = 0; "
          "reset instants located by TOMS 748, event_location.h):",
          ["case", "CPU per sample", "resets per sample", "CPU per located reset"],
          [[k.split('/', 1)[1], fmt(ns(b)), f"{b['resets_per_sample']:.2f}",
            f"{b['us_per_reset']:.1f} µs" if "us_per_reset" in b else "–"] for k, b in located.items()])
if not core and not parts:
    # Wall time first: the grid's workers are forked processes, whose CPU the parent's clock misses.
    skip = {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads", "iterations",
            "real_time", "cpu_time", "time_unit", "family_index", "per_family_instance_index",
            "aggregate_name", "aggregate_unit"}
    print("| benchmark | wall | CPU (this process) | counters |\n|---|---|---|---|")
    for k, b in med.items():
        counters = ", ".join(f"{c} {v:g}" for c, v in b.items() if c not in skip and isinstance(v, (int, float)))
        print(f"| {k} | {fmt(ns(b, 'real_time'))} | {fmt(ns(b))} | {counters} |")
    print()
PY
done
# Keep the sections bench/soak.sh and bench/valgrind_node.sh wrote into the previous file.
/usr/bin/python3 "$REPO/bench/ros/results_section.py" --carry "$RESULTS" "$RESULTS.tmp" "Soak" "valgrind" "Reliability"
mv "$RESULTS.tmp" "$RESULTS"
echo "wrote $(rel "$RESULTS")"
cat "$RESULTS"

# Last step: the ROS node end to end benchmark (its own "Node end to end" section).
"$REPO/bench/node_bench.sh"
