# Shared by bench/node_bench.sh, bench/soak.sh, bench/valgrind_node.sh (sourced).
export PATH="/usr/bin:/bin:${PATH}"
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
WS="${RUIO_WS:-$REPO/build}"
BIN="$WS/devel/lib/reset_uio"
RESULTS="$REPO/bench/RESULTS.md"
# The bench nodes are built only with -DRESET_UIO_BUILD_BENCHMARKS=ON (./scripts/ruio bench).
need_bench_nodes() {
  local n
  for n in "$@"; do
    [ -x "$BIN/$n" ] || { echo "$BIN/$n is missing: build with ./scripts/ruio bench" \
      "(or catkin_make -DRESET_UIO_BUILD_BENCHMARKS=ON)" >&2; exit 1; }
  done
}
rel() { printf '%s' "${1#"$REPO"/}"; }   # a path as printed: from the repository root
set +u
# shellcheck disable=SC1091
source "$WS/devel/setup.bash"
set -u
PIDS=()

start_master() {  # start_master PORT LOGDIR
  export ROS_MASTER_URI="http://127.0.0.1:$1" ROS_IP=127.0.0.1
  export ROS_LOG_DIR="$2/ros_log" ROS_HOME="$2/ros_home"
  mkdir -p "$ROS_LOG_DIR" "$ROS_HOME"
  roscore -p "$1" >"$2/roscore.log" 2>&1 &
  MASTER_PID=$!
  PIDS+=("$MASTER_PID")
  for _ in $(seq 100); do rosparam list >/dev/null 2>&1 && return 0; sleep 0.2; done
  echo "roscore on port $1 did not come up (log $(rel "$2/roscore.log"))" >&2; return 1
}

cleanup() {
  local p
  for p in "${PIDS[@]}"; do kill -INT "$p" 2>/dev/null || true; done
  sleep 1
  for p in "${PIDS[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
}

# reset_uio_node as launch/observer.launch runs it: the observer + node params in ~.
start_node() {  # start_node LOGDIR [remaps...]; sets NODE_PID
  local log="$1"; shift
  rosparam load "$REPO/config/paper_example_observer.yaml" /reset_uio
  rosparam load "$REPO/config/paper_example_node.yaml" /reset_uio
  "$BIN/reset_uio_node" __name:=reset_uio "$@" >"$log/node.log" 2>&1 &
  NODE_PID=$!
  PIDS+=("$NODE_PID")
}

cpu_ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }   # utime + stime, clock ticks
rss_kb() { awk '/^VmRSS:/ {print $2}' "/proc/$1/status"; }
kv() { sed -n "s/.*[ ]$2=\([^ ]*\).*/\1/p" <<<" $1" | head -1; }   # kv "LINE" key
machine_line() {
  local cpu; cpu="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
  echo "nproc $(nproc), CPU: ${cpu:-unknown}, load average $(cut -d' ' -f1-3 /proc/loadavg), $(date -u '+%Y-%m-%d %H:%M:%S UTC'), git $(git -C "$REPO" rev-parse --short HEAD 2>/dev/null || echo "?")$(git -C "$REPO" diff --quiet 2>/dev/null || echo "+dirty")"
}
