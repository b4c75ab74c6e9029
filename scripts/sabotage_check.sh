#!/usr/bin/env bash
# The proof that `./scripts/ruio test` cannot hide a test that did not run: on a scratch copy
# of the package, one rostest source gets a compile error and one unit gtest case is renamed
# DISABLED_; the counting path must then fail and name both. Then the scratch copy is deleted.
#   scripts/sabotage_check.sh WS RESULTS     (WS: the Release workspace, built; RESULTS: its test_results)
# What runs is the real path, cut to two targets so that it costs about a minute, not a
# scratch build of the whole package (~6 min): the scratch package is configured by
# catkin_make (its own CMakeLists.txt and cmake/tests.cmake), make builds the sabotaged
# rostest node and unit gtest (TARGET/fast: without their libraries, which the gtest links
# from WS: the same sources), the make log and status go through scripts/junit_case.py as the
# `ros_tests` stage does, the gtest binary runs as scripts/sanitize_tests.sh runs it, and
# scripts/count_test_results.py counts the scratch results against test/manifest.txt, the
# other result files copied from RESULTS (the real run's, or none).
# Exit code 0 when the count failed and named both sabotages, 1 otherwise.
set -eo pipefail
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
WS="${1:?usage: $0 WS RESULTS}"
RESULTS="${2:?usage: $0 WS RESULTS}"
JOBS="${RUIO_JOBS:-2}"
ROSTEST=bad_clock           # its source gets a compile error
GTEST=test_atomic_file      # its first case is renamed DISABLED_
SCRATCH="$WS/sabotage"
PKG="$SCRATCH/src/reset_uio"
log() { printf '[sabotage] %s\n' "$*"; }
trap 'rm -rf "$SCRATCH"' EXIT

rm -rf "$SCRATCH"; mkdir -p "$PKG" "$SCRATCH/results"
(cd "$REPO" && git ls-files -z --cached --others --exclude-standard | tar --null -T - -cf -) | tar -xf - -C "$PKG"

# The two sabotages.
rostest_src="$PKG/test/integration/$ROSTEST.cpp"
sed -i '1i #error "sabotage_check: this rostest source must not compile"' "$rostest_src"
gtest_src="$(find "$PKG/test/unit" -name "$GTEST.cpp" | head -1)"
[ -n "$gtest_src" ] || { log "no test/unit/**/$GTEST.cpp"; exit 1; }
disabled="$(grep -m1 -oE '^TEST\(\w+, \w+\)' "$gtest_src" | sed -E 's/^TEST\((\w+), (\w+)\)/\1.DISABLED_\2/')"
sed -i -E '0,/^TEST\((\w+), (\w+)\)/s//TEST(\1, DISABLED_\2)/' "$gtest_src"
log "sabotaged: $ROSTEST.cpp (#error), $GTEST: $disabled"

if [ -f /opt/ros/noetic/setup.bash ]; then set +u; source /opt/ros/noetic/setup.bash; fi
start=$SECONDS
# Configure (no compile): the scratch package's own CMake, unit gtests on, no PCH (two files).
cfg=(--source "$SCRATCH/src" -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release
     -DRESET_UIO_UNIT_TESTS=ON -DRESET_UIO_PCH=OFF)
(cd "$SCRATCH" && catkin_make "${cfg[@]}" help >"$SCRATCH/configure.log" 2>&1) || {
  tail -n 30 "$SCRATCH/configure.log"; log "the scratch package did not configure"; exit 1; }
log "configured in $((SECONDS - start)) s"
# The generated message headers and the core library the two targets need, from WS.
mkdir -p "$SCRATCH/devel/include" "$SCRATCH/devel/lib"
cp -r "$WS/devel/include/reset_uio" "$SCRATCH/devel/include/"
cp -a "$WS"/devel/lib/libreset_uio_core.so* "$SCRATCH/devel/lib/"

# The stage as scripts/ruio runs it: make's log and status through junit_case.py.
mkdir -p "$SCRATCH/results/extra" "$SCRATCH/results/sanitized"
rc=0
(cd "$SCRATCH" && catkin_make "${cfg[@]}" -j"$JOBS" --make-args -k "$ROSTEST/fast" "$GTEST/fast") \
  >"$SCRATCH/ros_tests.log" 2>&1 || rc=$?
/usr/bin/python3 "$PKG/scripts/junit_case.py" "$SCRATCH/results/extra/ros_tests.xml" ros_tests "$rc" \
  "$((SECONDS - start))" "$SCRATCH/ros_tests.log"
log "make exit $rc after $((SECONDS - start)) s"
bin="$SCRATCH/devel/lib/reset_uio/$GTEST"
[ -x "$bin" ] || { tail -n 30 "$SCRATCH/ros_tests.log"; log "$GTEST did not build"; exit 1; }
(cd "$PKG" && "$bin" --gtest_output="xml:$SCRATCH/results/sanitized/$GTEST.xml") >"$SCRATCH/$GTEST.log" 2>&1 || true

# Every other result file of the real run, but those of the two sabotaged tests.
if [ -d "$RESULTS" ]; then
  (cd "$RESULTS" && find . -name '*.xml' ! -path ./extra/ros_tests.xml ! -path ./extra/sabotage_check.xml \
     ! -path "./sanitized/$GTEST.xml" ! -path "./reset_uio/rosunit-$ROSTEST.xml" \
     ! -path "./reset_uio/rostest-test_integration_$ROSTEST.xml" -print0 | tar --null -T - -cf -) | tar -xf - -C "$SCRATCH/results"
fi

count_rc=0
/usr/bin/python3 "$PKG/scripts/count_test_results.py" "$SCRATCH/results" --manifest "$PKG/test/manifest.txt" \
  --allowed-skips "$PKG/test/allowed_skips.txt" >"$SCRATCH/count.log" 2>&1 || count_rc=$?
cat "$SCRATCH/count.log"
last="$(tail -n 1 "$SCRATCH/count.log")"
ok=1
[ "$count_rc" -ne 0 ] || { log "the count passed a sabotaged package"; ok=0; }
[[ "$last" =~ ^[0-9]+\ passed,\ [1-9][0-9]*\ failed,\ [0-9]+\ skipped$ ]] || { log "closing line: '$last'"; ok=0; }
grep -q "^FAILED: extra/ros_tests.xml: .*failed to build: $ROSTEST (.*#error" "$SCRATCH/count.log" ||
  { log "the compile error of $ROSTEST.cpp is not named"; ok=0; }
grep -q "^FAILED: reset_uio/rosunit-$ROSTEST.xml: missing" "$SCRATCH/count.log" ||
  { log "the missing result of the rostest $ROSTEST is not named"; ok=0; }
grep -qF "FAILED: sanitized/$GTEST.xml: $disabled not run (disabled)" "$SCRATCH/count.log" ||
  { log "the disabled case $disabled is not named"; ok=0; }
log "$((SECONDS - start)) s"
[ "$ok" = 1 ] && log "ok: the count failed and named $ROSTEST (compile error) and $disabled (disabled)"
[ "$ok" = 1 ]
