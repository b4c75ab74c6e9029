#!/usr/bin/env bash
# reset_uio_node under valgrind memcheck (--leak-check=full) through the bad-input scenario:
# rostest bench/ros/valgrind_node.test (test/integration/bad_input.cpp as the test node; not
# part of the test command). Prints valgrind's summary (errors, definitely lost) and writes the
# "valgrind" section of bench/RESULTS.md. Needs the bad_input and reset_uio_node targets built.
#   bench/valgrind_node.sh          (RUIO_WS = catkin workspace, default <repo>/build)
set -eo pipefail
# shellcheck source=bench/ros/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/ros/common.sh"
command -v valgrind >/dev/null || { echo "valgrind not installed (apt-get install valgrind)" >&2; exit 1; }
OUT="$WS/bench_results/valgrind"
rm -rf "$OUT"; mkdir -p "$OUT"
export RUIO_VALGRIND_LOG="$OUT/valgrind.%p.log" ROS_LOG_DIR="$OUT/ros_log" ROS_HOME="$OUT/ros_home"
MACHINE="$(machine_line)"
set +e
rostest --text "$REPO/bench/ros/valgrind_node.test" >"$OUT/rostest.log" 2>&1
test_rc=$?
set -e
log="$(ls "$OUT"/valgrind.*.log 2>/dev/null | head -1)"
[ -n "$log" ] || { tail -40 "$OUT/rostest.log"; echo "no valgrind log" >&2; exit 1; }
# valgrind's exit code: roslaunch logs "process has died [pid N, exit code C ..." when it is not 0.
vg_exit="$(grep -o 'reset_uio-1\] process has died \[pid [0-9]*, exit code [-0-9]*' "$OUT/rostest.log" | grep -o "exit code [-0-9]*" | head -1 || true)"
summary="$(sed -n '/HEAP SUMMARY/,$p' "$log" | sed 's/^==[0-9]*== //')"
errors="$(grep -o 'ERROR SUMMARY: [0-9,]* errors from [0-9,]* contexts' "$log" | tail -1 || true)"
definite="$(grep -o 'definitely lost: [0-9,]* bytes in [0-9,]* blocks' "$log" | tail -1 || true)"
tests="$(grep -E '^\[ *(PASSED|FAILED) *\]|Tests run|Failures:|Errors:' "$OUT/rostest.log" | tr -s ' ' | head -6 | tr '\n' ';' || true)"
echo "$summary"
echo "rostest exit $test_rc; node: ${vg_exit:-exit code 0 (not reported as died)}; $tests"
{
  echo "Written by \`bench/valgrind_node.sh\` (measured): reset_uio_node under \`valgrind --leak-check=full"
  echo "--error-exitcode=42\` through the bad-input rostest (bench/ros/valgrind_node.test → test/integration/bad_input.cpp)."
  echo
  echo "- machine: $MACHINE; $(valgrind --version)"
  echo "- rostest exit code $test_rc; gtest: ${tests:-?}"
  echo "- node under valgrind: ${vg_exit:-exit code 0 (roslaunch reported no non-zero exit)}"
  echo "- ${errors:-ERROR SUMMARY: not found}; ${definite:-definitely lost: not reported (no leaks)}"
  echo
  echo '```'
  echo "$summary"
  echo '```'
} >"$OUT/section.md"
python3 "$REPO/bench/ros/results_section.py" "$RESULTS" "valgrind" "$OUT/section.md"
echo "wrote the 'valgrind' section of $RESULTS (full log $log)"
