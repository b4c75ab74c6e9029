#!/usr/bin/env bash
# Builds and runs reset_uio's libFuzzer targets (clang-14, -fsanitize=fuzzer,address,undefined).
#   test/fuzz/run_fuzzers.sh [SECONDS_PER_TARGET=30] [TARGET...]
# Targets: fuzz_observer_yaml fuzz_plant_yaml fuzz_sample_input (default: all three).
# Builds in $RUIO_FUZZ_BUILD (default <repo>/build/fuzz): the needed src/core/<room>/*.cpp compiled
# directly with clang (recompiled when the source, any header, this script or the coverage
# ignore list is newer than its object).
# Each target runs for SECONDS with seeds from test/fuzz/seeds/<target>/ and a working
# corpus in the build dir; a crashing input is copied to test/fuzz/regressions/ and the
# script exits non-zero. A regression input can be replayed with: <binary> <file>.
set -uo pipefail
export PATH="/usr/bin:/bin:${PATH}"
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
REPO="$(cd "$HERE/../.." && pwd)"
SECONDS_PER="${1:-30}"; shift || true
TARGETS=("$@"); [ ${#TARGETS[@]} -gt 0 ] || TARGETS=(fuzz_observer_yaml fuzz_plant_yaml fuzz_sample_input)
OUT="${RUIO_FUZZ_BUILD:-$REPO/build/fuzz}"
JOBS="${RUIO_JOBS:-2}"
CXX="${CXX_FUZZ:-clang++-14}"
mkdir -p "$OUT/obj" "$HERE/regressions"

# No -g by default: line tables cost about a fifth of the compile (as in scripts/sanitize_tests.sh)
# and this build is part of the test command; a report still names the functions, and
# RUIO_FUZZ_DEBUG=1 adds -g for file:line.
FLAGS=(-std=c++17 -O1 -fno-omit-frame-pointer -fsanitize=address,undefined
       -fno-sanitize-recover=undefined -fsanitize-coverage-ignorelist="$HERE/coverage_ignorelist.txt"
       -DRUIO_SOURCE_DIR="\"$REPO\""
       -I"$REPO/include" -I"$REPO/src" -isystem /usr/include/eigen3 -isystem /usr/include/csdp)
[ "${RUIO_FUZZ_DEBUG:-0}" = 1 ] && FLAGS+=(-g)
LIBS=(-lyaml-cpp -lglog -lpthread -lslicot -llapack -lblas -lgfortran)  # SLICOT: the auto reset floor's Lyapunov solve

# The core files each target needs (the YAML parsers need no solver; the estimator no design).
CONFIG_SRCS=(config_io atomic_file errors number_text yaml_fields linear_system observer_config observer_flow reset_observer
             discretization)
SAMPLE_SRCS=("${CONFIG_SRCS[@]}" sampled_estimator initial_box vertex_supervisor event_location reset_law
             reset_event noise_floor noise_estimate lyapunov simulator metrics output_initialization
             value_bound stamp_check sample_check sampled_noise hull_interval interval_inflation)

# Objects are stale when older than their source, any header, this script or the ignore list.
newest_header=$( { find "$REPO/include" "$REPO/src/core" -name '*.h' -printf '%T@\n'
                   stat -c %Y "${BASH_SOURCE[0]}" "$HERE/coverage_ignorelist.txt"; } | sort -n | tail -1)
compile_obj() {  # $1 = core file stem (found in its room, src/core/<room>/$1.cpp)
  local src obj="$OUT/obj/$1.o"
  src="$(find "$REPO/src/core" -name "$1.cpp" | head -n 1)"
  [ -n "$src" ] || { echo "[fuzz] no src/core/*/$1.cpp" >&2; return 1; }
  if [ -f "$obj" ] && [ "$obj" -nt "$src" ] && \
     [ "$(stat -c %Y "$obj")" -ge "${newest_header%.*}" ]; then return 0; fi
  "$CXX" "${FLAGS[@]}" -fsanitize=fuzzer-no-link -c "$src" -o "$obj"
}

build_target() {  # $1 = target, rest = core stems
  local t="$1"; shift
  local stem objs=() pids=() rc=0
  for stem in "$@"; do
    objs+=("$OUT/obj/$stem.o")
    compile_obj "$stem" & pids+=($!)
    if [ ${#pids[@]} -ge "$JOBS" ]; then wait "${pids[0]}" || rc=1; pids=("${pids[@]:1}"); fi
  done
  for p in "${pids[@]}"; do wait "$p" || rc=1; done
  [ $rc -eq 0 ] || { echo "[fuzz] compiling the core for $t failed" >&2; return 1; }
  "$CXX" "${FLAGS[@]}" -fsanitize=fuzzer "$HERE/$t.cpp" "${objs[@]}" "${LIBS[@]}" -o "$OUT/$t"
}

declare -A SRCS=([fuzz_observer_yaml]="${CONFIG_SRCS[*]}" [fuzz_plant_yaml]="${CONFIG_SRCS[*]}"
                 [fuzz_sample_input]="${SAMPLE_SRCS[*]}")
status=0
summary=()
for t in "${TARGETS[@]}"; do
  [ -n "${SRCS[$t]:-}" ] || { echo "[fuzz] unknown target $t" >&2; exit 2; }
  echo "[fuzz] building $t" >&2
  # shellcheck disable=SC2086
  build_target "$t" ${SRCS[$t]} || { status=1; summary+=("$t: BUILD FAILED"); continue; }
  corpus="$OUT/corpus/$t"; art="$OUT/artifacts/$t"; mkdir -p "$corpus" "$art"
  dict=(); [ -f "$HERE/seeds/$t.dict" ] && dict=(-dict="$HERE/seeds/$t.dict")
  echo "[fuzz] running $t for ${SECONDS_PER}s" >&2
  log="$OUT/$t.log"
  # malloc_context_size=0: no allocation stacks while fuzzing (a third of the sample target's
  # time went to recording them); replaying a saved input (<binary> <file>) reports in full.
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ASAN_OPTIONS=detect_leaks=1:malloc_context_size=0 \
    "$OUT/$t" -max_total_time="$SECONDS_PER" -timeout="${RUIO_FUZZ_TIMEOUT:-10}" ${RUIO_FUZZ_SEED:+-seed=$RUIO_FUZZ_SEED} -rss_limit_mb=2048 -max_len=4096 \
      -print_final_stats=1 -artifact_prefix="$art/" "${dict[@]}" "$corpus" "$HERE/seeds/$t" \
      >"$log" 2>&1
  rc=$?
  execs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' | tail -1)
  cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1)
  # fuzz_sample_input counts the messages it fed to the estimator (one exec = a stream of them).
  msgs=$(grep -oE '^\[fuzz_sample_input\] messages [0-9]+' "$log" | grep -oE '[0-9]+$' | tail -1)
  inputs="${execs:-?} execs"; [ -n "$msgs" ] && inputs="$inputs ($msgs messages)"
  if [ $rc -ne 0 ]; then
    status=1
    for a in "$art"/*; do [ -f "$a" ] && cp "$a" "$HERE/regressions/$t-$(basename "$a")"; done
    summary+=("$t: FAILED (rc $rc) after $inputs; log $log; inputs copied to test/fuzz/regressions/")
    grep -m1 -A25 -E 'ERROR: (AddressSanitizer|libFuzzer|UndefinedBehaviorSanitizer)|runtime error|BUG at|==ERROR' "$log" >&2 || tail -30 "$log" >&2
  else
    summary+=("$t: ok, $inputs in ${SECONDS_PER}s, ${cov:-cov ?}, corpus $(ls "$corpus" | wc -l) inputs")
  fi
done
printf '[fuzz] %s\n' "${summary[@]}"
exit $status
