#!/usr/bin/env bash
# Soak: reset_uio_node (paper example configs) fed the paper example stream at
# 1 kHz for DURATION s in identical episodes of RUIO_SOAK_EPISODE s (default 30): after each
# the plant restarts at x(0) behind a 1.5 s pause (> max_gap), so the node reinitialises and
# every episode must reset the same way. Samples the node's VmRSS every RUIO_SOAK_SAMPLE s.
#   bench/soak.sh [DURATION=600]
# Checks: no y dropped (estimates == y sent), memory flat (after a warm-up of the first
# episode: last-quarter mean RSS ≤ first-quarter mean + 2 MB), no drift in reset behaviour
# (every episode has the first one's reset count and reset times within 1 ms), every episode
# converged (‖x̂ - x‖ < 0.05 over its last second). Writes the "Soak" section of bench/RESULTS.md.
set -eo pipefail
# shellcheck source=bench/ros/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/ros/common.sh"
need_bench_nodes latency_probe signal_publisher
DURATION="${1:-600}"
EPISODE="${RUIO_SOAK_EPISODE:-30}"
SAMPLE="${RUIO_SOAK_SAMPLE:-5}"
PORT="${RUIO_SOAK_PORT:-11631}"
RATE=1000
OUT="$WS/bench_results/soak_$DURATION"
rm -rf "$OUT"; mkdir -p "$OUT"
trap cleanup EXIT
HZ="$(getconf CLK_TCK)"
MACHINE_START="$(machine_line)"
EPISODES=$(awk -v d="$DURATION" -v e="$EPISODE" 'BEGIN{n = int(d / (e + 1.5)); print n < 1 ? 1 : n}')
COUNT=$((EPISODES * EPISODE * RATE))
echo "soak: $EPISODES episodes of $EPISODE s at $RATE Hz = $COUNT samples"

start_master "$PORT" "$OUT"
start_node "$OUT"
sleep 2
"$BIN/latency_probe" __name:=probe _topic:=/reset_uio/estimate _type:=estimate _count:="$COUNT" \
  _timeout:=$((DURATION + 60)) _check_state:=true _episode:="$EPISODE" >"$OUT/probe.log" 2>&1 &
PROBE=$!
( while kill -0 "$NODE_PID" 2>/dev/null; do echo "$(date +%s.%N) $(rss_kb "$NODE_PID")"; sleep "$SAMPLE"; done ) >"$OUT/rss" &
SAMPLER=$!; PIDS+=("$SAMPLER")
c0=$(cpu_ticks "$NODE_PID")
"$BIN/signal_publisher" __name:=pub _rate:=$RATE _count:="$COUNT" _episode:="$EPISODE" _gap:=1.5 \
  _min_u_subscribers:=1 _plant_file:="$REPO/config/paper_example_plant.yaml" >"$OUT/pub.log" 2>&1
wait "$PROBE" || true
c1=$(cpu_ticks "$NODE_PID")
kill "$SAMPLER" 2>/dev/null || true
alive=yes; kill -0 "$NODE_PID" 2>/dev/null || alive=no
cat "$OUT/pub.log" "$OUT/probe.log" | grep -E '^(PUBLISHER|PROBE)'

set +e
python3 - "$OUT" "$MACHINE_START" "$(machine_line)" "$EPISODE" "$c0" "$c1" "$HZ" "$alive" >"$OUT/section.md" <<'PY'
import re, sys
out, m0, m1, ep_len, c0, c1, hz, alive = sys.argv[1:9]
ep_len = float(ep_len)
kv = lambda line: dict(re.findall(r"(\w+)=(\S+)", line))
pub = kv(next(l for l in open(f"{out}/pub.log") if l.startswith("PUBLISHER")))
probe_lines = open(f"{out}/probe.log").read().splitlines()
probe = kv(next(l for l in probe_lines if l.startswith("PROBE")))
eps = [kv(l) for l in probe_lines if l.startswith("EPISODE")]
rss = [(float(a), int(b)) for a, b in (l.split() for l in open(f"{out}/rss") if len(l.split()) == 2)]
sent, got = int(pub["sent"]), int(probe["unique"])
t0 = rss[0][0]
warm = [r for r in rss if r[0] - t0 >= ep_len + 5]          # after the first episode
q = max(1, len(warm) // 4)
first = sum(r[1] for r in warm[:q]) / q / 1024; last = sum(r[1] for r in warm[-q:]) / q / 1024
mem_ok = last <= first + 2.0
times = lambda e: [float(x) for x in e["reset_t"].split(",")] if e["reset_t"] != "-" else []
ref = eps[0] if eps else None
drift = 0.0; count_ok = True
for e in eps:
    if int(e["resets"]) != int(ref["resets"]) or len(times(e)) != len(times(ref)):
        count_ok = False
    else:
        drift = max([drift] + [abs(a - b) for a, b in zip(times(e), times(ref))])
conv = [float(e["err_max_last_1s"]) for e in eps]
conv_ok = bool(conv) and max(conv) < 0.05 and float(eps[-1]["err_end"]) < 0.05
drops_ok = got == sent
cpu = 100 * (int(c1) - int(c0)) / int(hz) / float(pub["wall_s"])
ok = mem_ok and count_ok and drift < 1e-3 and conv_ok and drops_ok and alive == "yes"
print("Written by `bench/soak.sh` (measured).\n")
print(f"- start: {m0}\n- end: {m1}")
print(f"- reset_uio_node (paper example configs), 1 kHz paper example stream, {len(eps)} episodes of {ep_len:g} s "
      f"(plant back to x(0) after a 1.5 s pause > max_gap each time), {pub['wall_s']} s of stream\n")
print("| check | result |\n|---|---|")
print(f"| y sent / estimates received | {sent} / {got} → {'0 dropped' if drops_ok else str(sent - got) + ' dropped'} |")
print(f"| RSS (VmRSS every few s, {len(rss)} samples) | start {rss[0][1]/1024:.1f} MB, max {max(r[1] for r in rss)/1024:.1f} MB, "
      f"end {rss[-1][1]/1024:.1f} MB; after warm-up first-quarter mean {first:.2f} MB, last-quarter mean {last:.2f} MB → "
      f"{'flat' if mem_ok else 'GROWING'} |")
print(f"| resets per episode | {sorted(set(int(e['resets']) for e in eps))} (first episode at t = {ref['reset_t'] if ref else '-'} s) → "
      f"{'same in every episode' if count_ok else 'DIFFERENT'}, max reset-time deviation {drift*1e3:.3f} ms |")
print(f"| ‖x̂ − x‖ over each episode's last second | max {max(conv) if conv else float('nan'):.2e}, last episode at its end "
      f"{float(eps[-1]['err_end']) if eps else float('nan'):.2e} → {'converged' if conv_ok else 'NOT converged'} |")
print(f"| latency y stamp → estimate | p50 {float(probe['p50_us']):.0f} µs, p99 {float(probe['p99_us']):.0f} µs, max {float(probe['max_us']):.0f} µs |")
print(f"| node CPU | {cpu:.1f} % of one core; node alive at the end: {alive} |")
print(f"\n**Soak {'PASSED' if ok else 'FAILED'}.**")
sys.exit(0 if ok else 1)
PY
rc=$?
set -e
cat "$OUT/section.md"
python3 "$REPO/bench/ros/results_section.py" "$RESULTS" "Soak" "$OUT/section.md"
echo "wrote the 'Soak' section of $(rel "$RESULTS")"
exit $rc
