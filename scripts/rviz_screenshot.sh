#!/usr/bin/env bash
# Screenshot of rviz on the live paper example (doc/img/rviz.png): starts Xvfb on a free
# display, roslaunch reset_uio paper_example.launch rviz:=true (software GL) on a free
# ROS master port, waits, grabs the root window with ImageMagick `import`, cleans up.
#   scripts/rviz_screenshot.sh [OUTPUT.png] [WAIT_SECONDS]     (default doc/img/rviz.png, 10)
# Needs the workspace sourced (source devel/setup.bash), Xvfb and imagemagick.
set -euo pipefail
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="$(realpath -m "${1:-$REPO/doc/img/rviz.png}")"
WAIT="${2:-10}"
for tool in Xvfb import roslaunch; do
  command -v "$tool" >/dev/null || { echo "rviz_screenshot: $tool not found" >&2; exit 2; }
done
rospack find reset_uio >/dev/null || { echo "rviz_screenshot: source devel/setup.bash first" >&2; exit 2; }

DISPLAY_NUM=99  # first display with neither a lock file nor a socket
while [ -e "/tmp/.X${DISPLAY_NUM}-lock" ] || [ -e "/tmp/.X11-unix/X${DISPLAY_NUM}" ]; do
  DISPLAY_NUM=$((DISPLAY_NUM + 1))
done
PORT=$((11500 + RANDOM % 400))
while (exec 3<>"/dev/tcp/127.0.0.1/$PORT") 2>/dev/null; do PORT=$((PORT + 1)); done

WORK="$(mktemp -d)"
XVFB_PID="" LAUNCH_PID=""
cleanup() {
  [ -n "$LAUNCH_PID" ] && kill -INT "$LAUNCH_PID" 2>/dev/null && wait "$LAUNCH_PID" 2>/dev/null || true
  [ -n "$XVFB_PID" ] && kill "$XVFB_PID" 2>/dev/null && wait "$XVFB_PID" 2>/dev/null || true
  rm -rf "$WORK"
}
trap cleanup EXIT

Xvfb ":$DISPLAY_NUM" -screen 0 1280x800x24 -nolisten tcp >"$WORK/xvfb.log" 2>&1 &
XVFB_PID=$!
sleep 1
kill -0 "$XVFB_PID" 2>/dev/null || { cat "$WORK/xvfb.log" >&2; exit 1; }

export DISPLAY=":$DISPLAY_NUM" LIBGL_ALWAYS_SOFTWARE=1
export ROS_MASTER_URI="http://127.0.0.1:$PORT" ROS_HOME="$WORK/ros_home"
roslaunch -p "$PORT" "$(rospack find reset_uio)/launch/paper_example.launch" rviz:=true >"$WORK/launch.log" 2>&1 &
LAUNCH_PID=$!
sleep "$WAIT"
kill -0 "$LAUNCH_PID" 2>/dev/null || { tail -30 "$WORK/launch.log" >&2; exit 1; }
mkdir -p "$(dirname "$OUT")"
import -window root "$OUT"
echo "rviz_screenshot: wrote $OUT (display :$DISPLAY_NUM, master port $PORT, after ${WAIT} s)"
