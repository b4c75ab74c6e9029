#!/usr/bin/env bash
# Node end to end benchmark: signal_publisher sends the paper example u, y at
# 100 Hz, 1 kHz, 5 kHz to reset_uio_node (config/paper_example_observer.yaml +
# config/paper_example_node.yaml, as launch/observer.launch loads them) and, in the same run,
# to relay_node (bare roscpp: subscribe y, publish it). latency_probe measures drops and the
# latency y stamp -> arrival of ~estimate (resp. the relay's ~y), p50/p99; CPU share of the
# node / relay = Δ(utime+stime) of /proc/PID/stat over the phase's wall time.
#   bench/node_bench.sh            (RUIO_WS = catkin workspace, default <repo>/build)
# Env: RUIO_NODE_BENCH_PORT (default 11611), RUIO_NODE_BENCH_SPEC ("rate:count ...", default
# "100:1000 1000:5000 5000:5000"), RUIO_NODE_BENCH_RUNS (default 3: the p99 swings from run to
# run, so each goal is judged over the runs), RUIO_NODE_BENCH_BEFORE (rows of an earlier run,
# summarised beside: cp build/bench_results/node_bench/rows first). Writes the "Node end to end" section of
# bench/RESULTS.md.
set -eo pipefail
# shellcheck source=bench/ros/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/ros/common.sh"
need_bench_nodes relay_node latency_probe signal_publisher
PORT="${RUIO_NODE_BENCH_PORT:-11611}"
SPEC="${RUIO_NODE_BENCH_SPEC:-100:1000 1000:5000 5000:5000}"
RUNS="${RUIO_NODE_BENCH_RUNS:-3}"
OUT="$WS/bench_results/node_bench"
rm -rf "$OUT"; mkdir -p "$OUT"
trap cleanup EXIT
HZ="$(getconf CLK_TCK)"
MACHINE="$(machine_line)"
echo "machine: $MACHINE"

start_master "$PORT" "$OUT"
start_node "$OUT" y:=/node_in/y u:=/node_in/u
"$BIN/relay_node" __name:=relay y:=/relay_in/y >"$OUT/relay.log" 2>&1 &
RELAY_PID=$!; PIDS+=("$RELAY_PID")
# relay_uy: the same relay also subscribing u (and dropping it), fed u and y as the node is:
# beside the goals, which are against the bare relay, the floor of a process with two inputs.
"$BIN/relay_node" __name:=relay_uy _subscribe_u:=true y:=/relay_uy_in/y u:=/relay_uy_in/u >"$OUT/relay_uy.log" 2>&1 &
RELAY_UY_PID=$!; PIDS+=("$RELAY_UY_PID")
sleep 2
kill -0 "$NODE_PID" || { cat "$OUT/node.log"; exit 1; }

phase() {  # phase RUN WHO RATE COUNT -> one row in $OUT/rows
  local run="$1" who="$2" rate="$3" count="$4" topic type ns pid min_u
  if [ "$who" = node ]; then topic=/reset_uio/estimate type=estimate ns=/node_in pid=$NODE_PID min_u=1
  elif [ "$who" = relay_uy ]; then topic=/relay_uy/y type=signal ns=/relay_uy_in pid=$RELAY_UY_PID min_u=1
  else topic=/relay/y type=signal ns=/relay_in pid=$RELAY_PID min_u=0; fi
  local timeout; timeout=$(awk -v c="$count" -v r="$rate" 'BEGIN{print c / r + 40}')
  "$BIN/latency_probe" __name:=probe _topic:="$topic" _type:="$type" _count:="$count" \
    _timeout:="$timeout" >"$OUT/probe_${run}_${who}_$rate.log" 2>&1 &
  local probe=$!
  local c0 w0 c1 w1
  c0=$(cpu_ticks "$pid"); w0=$(date +%s.%N)
  "$BIN/signal_publisher" __name:=pub _rate:="$rate" _count:="$count" _ns:="$ns" \
    _min_u_subscribers:="$min_u" _plant_file:="$REPO/config/paper_example_plant.yaml" \
    >"$OUT/pub_${run}_${who}_$rate.log" 2>&1 || { cat "$OUT/pub_${run}_${who}_$rate.log"; return 1; }
  wait "$probe" || true
  c1=$(cpu_ticks "$pid"); w1=$(date +%s.%N)
  local pl pr; pl="$(grep '^PUBLISHER' "$OUT/pub_${run}_${who}_$rate.log")"; pr="$(grep '^PROBE' "$OUT/probe_${run}_${who}_$rate.log")"
  local sent recv cpu
  sent=$(kv "$pl" sent); recv=$(kv "$pr" unique)
  # CPU share over the stream's own wall time (publisher wall_s), ticks from the whole phase.
  cpu=$(awk -v a="$c0" -v b="$c1" -v hz="$HZ" -v w="$(kv "$pl" wall_s)" 'BEGIN{printf "%.1f", 100 * (b - a) / hz / w}')
  echo "$run $who $rate $sent $recv $((sent - recv)) $(kv "$pr" p50_us) $(kv "$pr" p99_us) $(kv "$pr" max_us) $cpu $(kv "$pl" late_p99_us) $(kv "$pr" out_of_order)" >>"$OUT/rows"
  echo "  run $run: $who @ $rate Hz: $pl | $pr | cpu ${cpu}%"
  sleep 1.5   # > max_gap: the node reinitialises on the next phase's first y
}

for run in $(seq "$RUNS"); do
  for rc in $SPEC; do
    rate="${rc%%:*}" count="${rc##*:}"
    phase "$run" node "$rate" "$count"
    phase "$run" relay "$rate" "$count"
    phase "$run" relay_uy "$rate" "$count"
  done
done
kill -0 "$NODE_PID" || echo "reset_uio_node died during the run" >&2

before=()   # RUIO_NODE_BENCH_BEFORE=ROWS [RUIO_NODE_BENCH_BEFORE_LABEL]: an earlier build's rows beside
[ -n "${RUIO_NODE_BENCH_BEFORE:-}" ] && before=("$RUIO_NODE_BENCH_BEFORE" "${RUIO_NODE_BENCH_BEFORE_LABEL:-Before}")
python3 "$REPO/bench/ros/node_bench_section.py" "$OUT/rows" "$MACHINE" "${before[@]}" >"$OUT/section.md"
echo; cat "$OUT/section.md"
python3 "$REPO/bench/ros/results_section.py" "$RESULTS" "Node end to end" "$OUT/section.md"
echo "wrote the 'Node end to end' section of $(rel "$RESULTS")"
