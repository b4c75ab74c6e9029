#!/usr/bin/env bash
# The main job (called by `./scripts/ruio demo` after the build, with devel/setup.bash sourced):
# the paper example live — plant_sim_node + reset_uio_node via paper_example.launch, headless,
# recorded to a bag — then the summary table and the figures in demo_output/, and the exact
# offline reproduction of the paper's Table tble-ISE by `ruio_design simulate`.
# The live run starts from the first y (x_hat0 from_output, doc/initialization.md); the
# paper's table keeps x_hat(0) = 0 explicitly (--xhat0=0,0,0: the paper's start, behind its
# numbers), and one offline row from y(0) is the live run's exact counterpart.
#   ./scripts/ruio demo [--law 1..4] [--epsilon E] [--observer FILE] [--duration S] [--rviz]
#                       [--xhat0 from_output|paper]
set -eo pipefail
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="$(realpath -m "${RUIO_DEMO_OUTPUT:-$REPO/demo_output}")"
rel() { printf '%s' "${1#"$REPO"/}"; }   # a path as printed: from the repository root
LAW=1 EPSILON=0.005 DURATION=20 RVIZ=false XHAT0=from_output
OBSERVER="$REPO/config/paper_example_observer.yaml"

usage() {
  cat <<'EOF'
usage: ./scripts/ruio demo [--law 1..4] [--epsilon E] [--observer FILE] [--duration S] [--rviz]
                           [--xhat0 from_output|paper]
  --law L          reset law of the live run and of the offline figures (default 1)
  --epsilon E      epsilon of (lyap-trm2) (default 0.005)
  --observer FILE  the observer (default config/paper_example_observer.yaml)
  --duration S     seconds of ROS time of the live run (default 20)
  --rviz           open rviz on the run (needs a display)
  --xhat0 MODE     the live run's x_hat(0): from_output (default: from the first y) or
                   paper (x_hat(0) = 0, the paper's start)
Writes demo_output/ (or $RUIO_DEMO_OUTPUT): run.bag, summary.json, the figures, offline/.
Exit code 0 only when estimates and resets were recorded.
EOF
}
while [ $# -gt 0 ]; do
  case "$1" in
    --law) LAW="$2"; shift 2 ;;
    --epsilon) EPSILON="$2"; shift 2 ;;
    --observer) OBSERVER="$(realpath "$2")"; shift 2 ;;
    --duration) DURATION="$2"; shift 2 ;;
    --rviz) RVIZ=true; shift ;;
    --xhat0) XHAT0="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "demo: unknown option $1" >&2; usage; exit 2 ;;
  esac
done
case "$LAW" in 1|2|3|4) ;; *) echo "demo: --law must be 1..4" >&2; exit 2 ;; esac
case "$XHAT0" in
  from_output) LIVE_XHAT0=from_output ;;
  paper) LIVE_XHAT0="[0, 0, 0]" ;;
  *) echo "demo: --xhat0 must be from_output or paper" >&2; exit 2 ;;
esac
[ -f "$OBSERVER" ] || { echo "demo: observer file $OBSERVER not found" >&2; exit 2; }
if [ "$RVIZ" = true ] && [ -z "${DISPLAY:-}" ]; then
  echo "demo: --rviz needs a display (DISPLAY is empty); running headless" >&2; RVIZ=false
fi

DESIGN_TOOL="$(catkin_find --first-only --libexec reset_uio ruio_design)"
[ -x "$DESIGN_TOOL" ] || { echo "demo: ruio_design not built" >&2; exit 1; }
mkdir -p "$OUT"
rm -f "$OUT/run.bag" "$OUT"/run.bag.active
export ROS_HOME="$OUT/ros_home" ROS_LOG_DIR="$OUT/ros_home/log"
PORT="${RUIO_DEMO_PORT:-$((11400 + RANDOM % 400))}"
export ROS_MASTER_URI="http://127.0.0.1:$PORT"

echo "== live run: paper_example.launch (law $LAW, epsilon $EPSILON, x_hat0 $LIVE_XHAT0, ${DURATION} s of ROS time)"
roslaunch -p "$PORT" "$REPO/launch/paper_example.launch" record:=true bag:="$OUT/run.bag" \
  law:="$LAW" epsilon:="$EPSILON" observer:="$OBSERVER" rviz:="$RVIZ" x_hat0:="$LIVE_XHAT0" \
  >"$OUT/roslaunch.log" 2>&1 &
LAUNCH_PID=$!
trap 'kill -INT $LAUNCH_PID 2>/dev/null || true' EXIT
roscore_up=false
for _ in $(seq 1 60); do
  if rostopic list >/dev/null 2>&1; then roscore_up=true; break; fi
  sleep 0.5
done
$roscore_up || { echo "demo: the ROS master did not come up (see $(rel "$OUT/roslaunch.log"))" >&2; exit 1; }
rostopic echo -n 1 /reset_uio/estimate >/dev/null 2>&1 || true   # blocks until the first estimate
sleep "$DURATION"
kill -INT $LAUNCH_PID 2>/dev/null || true
wait $LAUNCH_PID 2>/dev/null || true
trap - EXIT
[ -f "$OUT/run.bag" ] || { echo "demo: no bag was recorded (see $(rel "$OUT/roslaunch.log"))" >&2; exit 1; }

echo
echo "== summary of the live run (measured against ~true_state)"
# From the repository root, so that the figures are listed as demo_output/... paths.
(cd "$REPO" && /usr/bin/python3 scripts/plot_run.py "$(rel "$OUT/run.bag")" -o "$(rel "$OUT")" \
  --observer "$OBSERVER" --summary-json "$OUT/summary.json")

echo
echo "== offline, exact: Table tble-ISE (x(0) = (-5,-5,10), x2 in [-5,5], x_hat(0) = 0, t_end = 20 s)"
# --xhat0=0,0,0: the paper's start (simulate's default is from_output); its numbers need it.
for law in 1 2 3 4; do
  "$DESIGN_TOOL" simulate "$OBSERVER" --x0=-5,-5,10 --box-lower=-5,-5,10 \
    --box-upper=-5,5,10 --xhat0=0,0,0 --law=$law --epsilon="$EPSILON" --json >"$OUT/offline_law$law.json"
done
# the live run's exact counterpart when it started from y(0)
"$DESIGN_TOOL" simulate "$OBSERVER" --x0=-5,-5,10 --box-lower=-5,-5,10 \
  --box-upper=-5,5,10 --xhat0=from_output --law="$LAW" --epsilon="$EPSILON" --json >"$OUT/offline_from_output.json"
/usr/bin/python3 "$REPO/scripts/demo_report.py" table "$OUT"/offline_law{1,2,3,4}.json "$OUT/offline_from_output.json"
"$DESIGN_TOOL" simulate "$OBSERVER" --x0=-5,-5,10 --box-lower=-5,-5,10 \
  --box-upper=-5,5,10 --xhat0=0,0,0 --law="$LAW" --epsilon="$EPSILON" --csv="$OUT/offline_law$LAW.csv" >/dev/null
/usr/bin/python3 "$REPO/scripts/plot_run.py" "$OUT/offline_law$LAW.csv" -o "$OUT/offline" \
  --observer "$OBSERVER" >/dev/null
echo "  offline figures: $(rel "$OUT/offline")/*.png"

/usr/bin/python3 "$REPO/scripts/demo_report.py" check "$OUT/summary.json"
