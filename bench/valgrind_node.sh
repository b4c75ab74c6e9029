#!/usr/bin/env bash
# reset_uio_node under valgrind memcheck (--leak-check=full) through the bad-input scenario:
# the bad_input gtest (test/integration/bad_input.cpp) against the node on an own roscore (not
# part of the test command). Prints valgrind's summary (errors, definitely lost) and writes the
# "valgrind" section of bench/RESULTS.md. Needs the bad_input and reset_uio_node targets built.
#   bench/valgrind_node.sh          (RUIO_WS = catkin workspace, default <repo>/build)
set -eo pipefail
# shellcheck source=bench/ros/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/ros/common.sh"
command -v valgrind >/dev/null || { echo "valgrind not installed (apt-get install valgrind)" >&2; exit 1; }
OUT="$WS/bench_results/valgrind"
rm -rf "$OUT"; mkdir -p "$OUT"
trap cleanup EXIT
MACHINE="$(machine_line)"
# Not through roslaunch: it SIGKILLs a node that takes > 15 s to exit, and valgrind's leak
# check at exit takes longer, so the summary was lost. Here the node gets SIGINT and all the
# time it needs.
start_master "${RUIO_VALGRIND_PORT:-11612}" "$OUT"
rosparam load "$REPO/config/paper_example_observer.yaml" /reset_uio
rosparam load "$REPO/config/paper_example_node.yaml" /reset_uio
rosparam set /reset_uio/max_gap 1.0
rosparam set /reset_uio/max_future 0.5
log="$OUT/valgrind.log"
valgrind --error-exitcode=42 --leak-check=full --show-leak-kinds=definite,indirect \
  --errors-for-leak-kinds=definite --num-callers=30 --log-file="$log" \
  "$BIN/reset_uio_node" __name:=reset_uio >"$OUT/node.log" 2>&1 &
VG_PID=$!
set +e
"$BIN/bad_input" --gtest_output="xml:$OUT/bad_input.xml" >"$OUT/test.log" 2>&1   # waits for the node
test_rc=$?
kill -INT "$VG_PID"
wait "$VG_PID"
vg_rc=$?
set -e
vg_exit="exit code $vg_rc"
summary="$(sed -n '/HEAP SUMMARY/,$p' "$log" | sed 's/^==[0-9]*== //')"
errors="$(grep -o 'ERROR SUMMARY: [0-9,]* errors from [0-9,]* contexts' "$log" | tail -1 || true)"
definite="$(grep -o 'definitely lost: [0-9,]* bytes in [0-9,]* blocks' "$log" | tail -1 || true)"
tests="$(grep -E '^\[ *(PASSED|FAILED) *\]' "$OUT/test.log" | tr -s ' ' | head -6 | tr '\n' ';' || true)"
echo "$summary"
echo "bad_input exit $test_rc; node under valgrind: $vg_exit; $tests"
{
  echo "Written by \`bench/valgrind_node.sh\` (measured): reset_uio_node under \`valgrind --leak-check=full"
  echo "--error-exitcode=42\` (own roscore, paper example params) driven by the bad-input gtest"
  echo "(test/integration/bad_input.cpp); the node is stopped with SIGINT and valgrind runs to its end."
  echo
  echo "- machine: $MACHINE; $(valgrind --version)"
  echo "- bad_input exit code $test_rc; gtest: ${tests:-?}"
  echo "- node under valgrind: $vg_exit (42 = valgrind found errors)"
  echo "- ${errors:-ERROR SUMMARY: not found}; ${definite:-definitely lost: not reported (no leaks)}"
  echo
  echo '```'
  echo "$summary"
  echo '```'
} >"$OUT/section.md"
python3 "$REPO/bench/ros/results_section.py" "$RESULTS" "valgrind" "$OUT/section.md"
echo "wrote the 'valgrind' section of $(rel "$RESULTS") (full log $(rel "$log"))"
[ "$test_rc" -eq 0 ] && [ "$vg_rc" -eq 0 ]
