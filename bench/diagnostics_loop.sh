#!/usr/bin/env bash
# /diagnostics of reset_uio_node under `rosbag play --clock --loop` (the diagnostics after a time jump: the
# updater, scheduled by ROS time, went silent after the first pass: 11 messages in 45 s).
#   bench/diagnostics_loop.sh [BAG_SECONDS=10] [PLAY_SECONDS=45] [OUT_DIR=/tmp/ruio_diag_loop]
# Records BAG_SECONDS of the paper example's y, u (plant_sim_node, 100 Hz), then plays the
# bag looped with /use_sim_time for PLAY_SECONDS of wall time into the node and prints the
# node's "reset_uio: inputs" reports received, their rate, the last time_jump_back count and
# y received / dropped. RUIO_WS=/other/build measures another build's node (e.g. main's).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=bench/ros/common.sh
source "$HERE/ros/common.sh"
BAG_SECONDS="${1:-10}"; PLAY_SECONDS="${2:-45}"; OUT="${3:-/tmp/ruio_diag_loop}"
mkdir -p "$OUT"
trap cleanup EXIT
start_master 11736 "$OUT"
rosparam set /use_sim_time false
rosparam set /plant_sim/plant_file "$REPO/config/paper_example_plant.yaml"
rosparam load "$REPO/config/paper_example_sim.yaml" /plant_sim
"$BIN/plant_sim_node" __name:=plant_sim >"$OUT/plant.log" 2>&1 &
PLANT_PID=$!
PIDS+=("$PLANT_PID")
rosbag record -q -O "$OUT/loop.bag" --duration="$BAG_SECONDS" /y /u >"$OUT/record.log" 2>&1
kill -INT "$PLANT_PID"
rosparam set /use_sim_time true
start_node "$OUT"
for _ in $(seq 100); do rostopic list 2>/dev/null | grep -q /reset_uio/design && break; sleep 0.2; done
rosbag play -q --clock --loop "$OUT/loop.bag" >"$OUT/play.log" 2>&1 &
PIDS+=("$!")
python3 - "$PLAY_SECONDS" "$HERE/ros" <<'PY'
import sys, time, rospy
sys.path.insert(0, sys.argv[2])
from diagnostic_values import status_values
seconds = float(sys.argv[1])
reports, last = 0, {}
def on_diag(raw):
    global reports, last
    kv = status_values(raw, "reset_uio: inputs")
    if kv:
        reports += 1
        last = kv
rospy.init_node("diag_loop", anonymous=True)
rospy.Subscriber("/diagnostics", rospy.AnyMsg, on_diag)
start = time.time()
while time.time() - start < seconds: time.sleep(0.1)
print("%d inputs reports in %.0f s of wall time (%.2f Hz); rejected time_jump_back %s; "
      "y received %s, y dropped %s"
      % (reports, seconds, reports / seconds, last.get("rejected time_jump_back"),
         last.get("y received"), last.get("y dropped", "(no such key)")))
PY
