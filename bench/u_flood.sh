#!/usr/bin/env bash
# Floods reset_uio_node's u topic and reports its RSS before and after (the u history bound: u
# stamps that did not advance were all kept, RSS 18.5 -> 51.9 MB after 600 000 of them).
#   bench/u_flood.sh [MESSAGES=600000] [MODE=same|advancing] [OUT_DIR=/tmp/ruio_u_flood]
# same: every u stamped t = 1000 s (one accepted, the rest input_stamp_not_increasing);
# advancing: 1 us apart (all inside input_history, so the 20 000-sample bound trims them).
# Prints messages sent, u received / refused from /diagnostics, VmRSS before and after (kB).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=bench/ros/common.sh
source "$HERE/ros/common.sh"
MESSAGES="${1:-600000}"; MODE="${2:-same}"; OUT="${3:-/tmp/ruio_u_flood}"
mkdir -p "$OUT"
trap cleanup EXIT
start_master 11735 "$OUT"
start_node "$OUT"
rss() { awk '/VmRSS/ {print $2}' "/proc/$NODE_PID/status"; }
for _ in $(seq 100); do rostopic list 2>/dev/null | grep -q /reset_uio/design && break; sleep 0.2; done
sleep 1
before=$(rss)
python3 - "$MESSAGES" "$MODE" "$HERE/ros" <<'PY'
import sys, time, rospy
sys.path.insert(0, sys.argv[3])
from diagnostic_values import status_values
from reset_uio.msg import Signal
n, mode = int(sys.argv[1]), sys.argv[2]
rospy.init_node("u_flood", anonymous=True)
pub = rospy.Publisher("/u", Signal, queue_size=100000, tcp_nodelay=True)
counts = {}
def on_diag(raw):
    kv = status_values(raw, "reset_uio: inputs")
    if kv: counts.update(kv)
rospy.Subscriber("/diagnostics", rospy.AnyMsg, on_diag)
while pub.get_num_connections() == 0: time.sleep(0.05)
msg = Signal(data=[0.0])
for k in range(n):
    t = 1000.0 if mode == "same" else 1000.0 + 1e-6 * k
    msg.header.stamp = rospy.Time.from_sec(t)
    pub.publish(msg)
    if k % 1000 == 999: time.sleep(0.002)  # let the node's queue (1000) drain
time.sleep(3.0)
print("sent %d (%s), u received %s, rejected input_stamp_not_increasing %s"
      % (n, mode, counts.get("u received"), counts.get("rejected input_stamp_not_increasing")))
PY
after=$(rss)
echo "VmRSS before ${before} kB, after ${after} kB"
