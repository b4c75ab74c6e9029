#!/usr/bin/env bash
# Builds reset_uio_core, ruio_design and the unit gtests (test/unit/<room>/*.cpp) with
# AddressSanitizer + UndefinedBehaviorSanitizer (CMake option RUIO_SANITIZE) in a workspace
# of their own and runs every unit gtest, one JUnit XML per binary in OUT_DIR.
#   scripts/sanitize_tests.sh OUT_DIR            (workspace: $RUIO_SAN_WS, default /tmp/ruio_ws_san)
#   RUIO_SAN_LIST=1 scripts/sanitize_tests.sh OUT_DIR   prints the unit tests it would run, builds nothing
# Built -O1 without debug info: -g1's line tables cost 22 % of the compile (test_sampled_estimator.cpp:
# 23.0 s against 18.0 s), and this build is half of a test command that must stay under 30 min;
# a report still names the functions (the symbol table). RUIO_SAN_DEBUG=1 builds -O1 -g1 for
# file:line in the reports (-O2 -g took 4x as long to compile, 37 min here).
# `./scripts/ruio test` runs it with OUT_DIR in its test_results, so every sanitized gtest
# case is counted in the final `N passed, N failed` beside the normal runs.
# Exit code: 0 all pass, 1 a test failed or a sanitizer reported (also in a child process: the
# report files of OUT_DIR/sanitizer_logs/, exit code 86), 2 bad usage / build failure.
# Only the core and the unit tests are built (no ROS nodes, rostests or benchmarks); the
# tests that run ruio_design (test_cli_design, test_paper_scenario, ...) run the sanitized one.
set -eo pipefail
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-}"
[ -n "$OUT" ] || { echo "usage: $0 OUT_DIR" >&2; exit 2; }
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
WS="${RUIO_SAN_WS:-/tmp/ruio_ws_san}"
JOBS="${RUIO_JOBS:-2}"
log() { printf '[sanitize] %s\n' "$*" >&2; }
# Every unit test of every room (cmake/tests.cmake globs the same; binaries are named by file).
mapfile -t TESTS < <(find "$REPO/test/unit" -name '*.cpp' -printf '%f\n' | sed 's/\.cpp$//' | sort)
[ "${#TESTS[@]}" -gt 0 ] || { log "no unit tests found under $REPO/test/unit"; exit 2; }
if [ "${RUIO_SAN_LIST:-0}" = 1 ]; then printf '%s\n' "${TESTS[@]}"; exit 0; fi  # the listing only

if [ -f /opt/ros/noetic/setup.bash ]; then set +u; source /opt/ros/noetic/setup.bash; fi
# The source space $WS/.src (scripts/source_space.sh): this workspace lies in the repo
# (build/.san), so the package there links the repo's entries but build/ (no loop).
# shellcheck source=scripts/source_space.sh
source "$REPO/scripts/source_space.sh"
SRC="$(ruio_source_space "$WS" "$REPO")"
SAN_FLAGS="-O1"
if [ "${RUIO_SAN_DEBUG:-0}" = 1 ]; then SAN_FLAGS="-O1 -g1"; fi
start=$SECONDS
log "building reset_uio_core, ruio_design and ${#TESTS[@]} unit tests in $WS (log: $WS/build.log)"
# catkin_make configures the workspace, then makes only ruio_unit_tests (cmake/tests.cmake: every
# unit test, hence the core and ruio_design). One goal: make -j parallelises across the tests
# (listed one by one they were built one after the other: CMake's Makefile is .NOTPARALLEL).
(cd "$WS" && catkin_make --source "$SRC" -DPYTHON_EXECUTABLE=/usr/bin/python3 \
   -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$SAN_FLAGS" -DRUIO_SANITIZE=ON -j"$JOBS" ruio_unit_tests >"$WS/build.log" 2>&1) || {
  tail -n 40 "$WS/build.log" >&2; log "build failed"; exit 2; }
log "build: $((SECONDS - start)) s"

BIN="$WS/devel/lib/reset_uio"
# This workspace's sanitized libreset_uio_core.so first: the test command has the Release
# workspace's devel/setup.bash sourced, and LD_LIBRARY_PATH beats the binaries' RUNPATH, so the
# sanitized tests would load the Release core (Eigen then frees with the other allocator).
export LD_LIBRARY_PATH="$WS/devel/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
# halt_on_error makes a UBSan report fail the test (it only prints by default). Every report,
# also one of a child process (the ruio_design a test runs, whose stderr it may keep, drop or
# expect an exit 1 from), goes to a file under $LOGS (log_path, one per process) and exits 86,
# no exit code a test expects: a test whose processes left such a file fails, naming it.
LOGS="$OUT/sanitizer_logs"
rm -rf "$LOGS"; mkdir -p "$LOGS"
ASAN_BASE="detect_leaks=1:halt_on_error=1:abort_on_error=0:exitcode=86:${ASAN_OPTIONS:-}"
UBSAN_BASE="print_stacktrace=1:halt_on_error=1:exitcode=86:${UBSAN_OPTIONS:-}"
failed=0
run_start=$SECONDS
for t in "${TESTS[@]}"; do
  t_start=$SECONDS
  rc=0
  export ASAN_OPTIONS="$ASAN_BASE:log_path=$LOGS/$t.asan" UBSAN_OPTIONS="$UBSAN_BASE:log_path=$LOGS/$t.ubsan"
  (cd "$REPO" && "$BIN/$t" --gtest_output="xml:$OUT/$t.xml") >"$OUT/$t.log" 2>&1 || rc=$?
  reports=("$LOGS/$t".*)
  [ -e "${reports[0]}" ] || reports=()
  if [ ${#reports[@]} -gt 0 ] || grep -qE "ERROR: (Address|Leak)Sanitizer|runtime error:" "$OUT/$t.log"; then
    [ "$rc" -ne 0 ] || rc=99  # a report of a child process: the test itself may have passed
  fi
  if [ "$rc" -ne 0 ]; then
    failed=$((failed + 1))
    log "FAIL $t (exit $rc, $((SECONDS - t_start)) s), see $OUT/$t.log${reports:+ and ${reports[*]}}"
    # A sanitizer report, or an abort before gtest wrote its XML: one failing case naming it.
    if [ ! -s "$OUT/$t.xml" ] || [ ${#reports[@]} -gt 0 ] || [ "$rc" -eq 99 ]; then
      msg=$(cat "${reports[@]}" "$OUT/$t.log" 2>/dev/null | grep -m1 -E "ERROR: |runtime error:" | sed 's/[<>&"]/_/g' || true)
      where="${reports[*]:-$OUT/$t.log}"
      printf '<?xml version="1.0"?>\n<testsuites><testsuite name="%s_sanitizer" tests="1" failures="1">'\
'<testcase classname="sanitizer" name="%s"><failure message="exit %s: %s (%s)"/></testcase>'\
'</testsuite></testsuites>\n' "$t" "$t" "$rc" "$msg" "${where//\"/_}" >"$OUT/${t}_sanitizer.xml"
    fi
  else
    log "ok   $t ($((SECONDS - t_start)) s)"
  fi
done
log "${#TESTS[@]} binaries, $failed failed; tests $((SECONDS - run_start)) s, total $((SECONDS - start)) s"
[ "$failed" -eq 0 ]
