#!/usr/bin/env bash
# The reliability attacks (stamps, restarts, huge values; the derived reset floor, log floods)
# against a live reset_uio_node (paper example
# configs), each on a fresh master and node; writes the "Reliability" section of bench/RESULTS.md.
#   bench/hostile_node.sh [OUT_DIR=/tmp/ruio_hostile] [--no-write]
# RUIO_NODE_LIB=DIR runs the node with DIR first on LD_LIBRARY_PATH (e.g. an older build's
# devel/lib, to measure "before"); it then prints the table (OUT_DIR/rows.md) without writing
# RESULTS.md. RUIO_BEFORE_ROWS=that rows.md (RUIO_BEFORE_NAME=its commit) adds it as a second table.
# Per attack: messages sent, floats checked on ~estimate, ~baseline_estimate, ~lyapunov and
# ~markers (poses, scales, points, colours), non-finite ones, estimates received, the
# rejection counts of /diagnostics, whether the node was alive at the end, VmRSS before/after (kB).
# Not part of the unit suite (about 1 min).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=bench/ros/common.sh
source "$HERE/ros/common.sh"
OUT="${1:-/tmp/ruio_hostile}"; WRITE=1
[ "${2:-}" = "--no-write" ] || [ -n "${RUIO_NODE_LIB:-}" ] && WRITE=0
mkdir -p "$OUT"
trap cleanup EXIT
PORT=11760
ROWS="$OUT/rows.md"; : >"$ROWS"

run_attack() {  # run_attack NAME SIM_TIME(true|false)
  local name="$1" sim="$2"
  PORT=$((PORT + 1))
  start_master "$PORT" "$OUT"
  rosparam set /use_sim_time "$sim"
  rosparam load "$REPO/config/paper_example_observer.yaml" /reset_uio
  rosparam load "$REPO/config/paper_example_node.yaml" /reset_uio
  LD_LIBRARY_PATH="${RUIO_NODE_LIB:+$RUIO_NODE_LIB:}${LD_LIBRARY_PATH:-}" \
    "$BIN/reset_uio_node" __name:=reset_uio >"$OUT/node_$name.log" 2>&1 &
  NODE_PID=$!; PIDS+=("$NODE_PID")
  for _ in $(seq 100); do rosservice list 2>/dev/null | grep -q /reset_uio/reinitialize && break; sleep 0.2; done
  sleep 0.5
  local before; before=$(rss_kb "$NODE_PID")
  python3 "$HERE/ros/hostile_attack.py" "$name" >"$OUT/attack_$name.txt" 2>"$OUT/attack_$name.err" || true
  local alive=yes after=-
  if kill -0 "$NODE_PID" 2>/dev/null; then after=$(rss_kb "$NODE_PID"); else alive="no (crashed)"; fi
  local line; line=$(tail -1 "$OUT/attack_$name.txt")
  echo "| $(kv "$line" attack | tr _ ' ') | $(kv "$line" inputs) | $(kv "$line" checked) | $(kv "$line" non_finite) | $(kv "$line" estimates) | $(kv "$line" max_abs) | $(kv "$line" counted | tr , ' ') | ${alive} | ${before} / ${after} |" | tee -a "$ROWS"
  kill -INT "$NODE_PID" 2>/dev/null || true; kill -INT "$MASTER_PID" 2>/dev/null || true
  sleep 1.5
}

run_attack stamp_max true       # the largest ros::Time stamp
run_attack stamp_1e9 true       # a far-future stamp at ROS time 0
run_attack restart_1e308 false  # a restart that overflows
run_attack reinit_1e160 false   # a huge box through ~reinitialize
run_attack y_1e300 false        # huge y values
run_attack reconfigure_floor_inf false  # the derived floor overflowing: refused, reconfigure still works
run_attack reinit_flood false           # ~reinitialize flood: log lines summarised
run_attack clock_two_sources true       # two interleaved /clock sources: time jumps back, summarised

{
  echo "Written by \`bench/hostile_node.sh\` (measured; the hardening of stamps, restarts and magnitudes)."
  echo
  echo "- $(machine_line)"
  echo "- reset_uio_node with the paper example configs, a fresh master and node per attack"
  echo
  echo "| attack | inputs | outputs checked (floats) | non-finite outputs | ~estimate + ~baseline_estimate messages | max \|x̂\| | counted (diagnostics; ~reinitialize refusals) | node alive | RSS before / after (kB) |"
  echo "|---|---|---|---|---|---|---|---|---|"
  cat "$ROWS"
  if [ -n "${RUIO_BEFORE_ROWS:-}" ]; then
    echo
    echo "Before the fix (\`RUIO_NODE_LIB\` = the node built from ${RUIO_BEFORE_NAME:-the previous commit}), same columns:"
    echo
    echo "| attack | inputs | outputs checked (floats) | non-finite outputs | ~estimate + ~baseline_estimate messages | max \|x̂\| | counted | node alive | RSS before / after (kB) |"
    echo "|---|---|---|---|---|---|---|---|---|"
    cat "$RUIO_BEFORE_ROWS"
  fi
} >"$OUT/section.md"
cat "$OUT/section.md"
[ "$WRITE" = 1 ] && python3 "$REPO/bench/ros/results_section.py" "$RESULTS" "Reliability" "$OUT/section.md"
exit 0
