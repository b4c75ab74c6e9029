#!/usr/bin/env python3
"""One reliability attack of bench/hostile_node.sh against a running reset_uio_node.
   hostile_attack.py stamp_max | stamp_1e9 | restart_1e308 | reinit_1e160 | y_1e300
                     | reconfigure_floor_inf | reinit_flood | clock_two_sources (sim time)
Prints one line: attack= inputs= checked= non_finite= estimates= max_abs= counted=reason:n,...
(counted also has log_lines_per_s: the node's /rosout lines over the attack, per second)
(max_abs: the largest finite |x_hat| entry on ~estimate, ~baseline_estimate)"""
import math
import struct
import sys
import time

import rospy
from reset_uio.msg import LyapunovValues, Signal, StateEstimate
from reset_uio.srv import Reinitialize

attack = sys.argv[1]
rospy.init_node("hostile_attack", anonymous=True)
sim = rospy.get_param("/use_sim_time", False)
stats = {"checked": 0, "non_finite": 0, "estimates": 0, "inputs": 0, "max_abs": 0.0}
counts = {}


def check(values):
    for v in values:
        stats["checked"] += 1
        stats["non_finite"] += not math.isfinite(v)


def on_estimate(m):
    stats["estimates"] += 1
    check(m.x_hat)
    stats["max_abs"] = max([stats["max_abs"]] + [abs(v) for v in m.x_hat if math.isfinite(v)])
    check([m.max_V, m.time_since_start])


def on_lyapunov(m):
    check(list(m.V) + list(m.s) + list(m.V_tau) + [m.max, m.law_lhs, m.law_rhs, m.law_margin, m.floor])


def on_markers(raw):  # visualization_msgs/MarkerArray by hand (no python visualization_msgs here)
    b, o = raw._buff, 0

    def take(fmt):
        nonlocal o
        v = struct.unpack_from(fmt, b, o)
        o += struct.calcsize(fmt)
        return v

    def skip_string():
        nonlocal o
        size, = take("<I")
        o += size
    markers, = take("<I")
    for _ in range(markers):
        take("<III")          # header seq, stamp
        skip_string()         # frame_id
        skip_string()         # ns
        take("<iii")          # id, type, action
        check(take("<10d"))   # pose (7), scale (3)
        check(take("<4f"))    # color
        take("<iiB")          # lifetime, frame_locked
        points, = take("<I")
        check(take("<%dd" % (3 * points)))
        colors, = take("<I")
        check(take("<%df" % (4 * colors)))
        skip_string(); skip_string()  # text, mesh_resource
        take("<B")


def on_diag(raw):  # diagnostic_msgs/DiagnosticArray by hand, as bench/u_flood.sh
    b, o = raw._buff, 12

    def string():
        nonlocal o
        size, = struct.unpack_from("<I", b, o)
        o += 4 + size
        return b[o - size:o].decode()
    string()
    n, = struct.unpack_from("<I", b, o)
    o += 4
    for _ in range(n):
        o += 1
        name = string(); string(); string()
        values, = struct.unpack_from("<I", b, o)
        o += 4
        kv = [(string(), string()) for _ in range(values)]
        if "reset_uio: inputs" in name:
            counts.update(dict(kv))


rospy.Subscriber("/reset_uio/estimate", StateEstimate, on_estimate, queue_size=10000)
rospy.Subscriber("/reset_uio/baseline_estimate", StateEstimate, on_estimate, queue_size=10000)
rospy.Subscriber("/reset_uio/lyapunov", LyapunovValues, on_lyapunov, queue_size=10000)
rospy.Subscriber("/reset_uio/markers", rospy.AnyMsg, on_markers, queue_size=100)
rospy.Subscriber("/diagnostics", rospy.AnyMsg, on_diag, queue_size=100)
from rosgraph_msgs.msg import Log  # noqa: E402
log_lines = []  # wall times of the node's /rosout lines


def on_log(m):
    if m.name == "/reset_uio":
        log_lines.append(time.time())


rospy.Subscriber("/rosout", Log, on_log, queue_size=10000)
u_pub = rospy.Publisher("/u", Signal, queue_size=10000, tcp_nodelay=True)
y_pub = rospy.Publisher("/y", Signal, queue_size=10000, tcp_nodelay=True)
clock_pub = None
if sim:
    from rosgraph_msgs.msg import Clock
    clock_pub = rospy.Publisher("/clock", Clock, queue_size=100)
deadline = time.time() + 10
while time.time() < deadline and (u_pub.get_num_connections() == 0 or y_pub.get_num_connections() == 0):
    time.sleep(0.05)
time.sleep(0.5)


def send(pub, stamp, data):
    m = Signal(data=data)
    m.header.stamp = stamp
    pub.publish(m)
    stats["inputs"] += 1


def clock(t):
    if clock_pub:
        clock_pub.publish(Clock(clock=rospy.Time.from_sec(t)))


Y, U, H = [-5.0, 10.0], [0.0], 0.01


def valid(t0, count=300):  # u then y at 100 Hz (the clock with them under sim time)
    for k in range(count):
        t = t0 + k * H
        clock(t)
        send(u_pub, rospy.Time.from_sec(t), U)
        send(y_pub, rospy.Time.from_sec(t), Y)
        time.sleep(0.003)
    return t0 + count * H


if attack in ("stamp_max", "stamp_1e9"):  # ROS time 0: no /clock yet
    stamp = rospy.Time(4294967295, 999999999) if attack == "stamp_max" else rospy.Time(1000000000, 0)
    send(y_pub, stamp, Y)
    time.sleep(0.5)
    clock(100.0)
    time.sleep(0.5)
    t_end = valid(100.0)
else:
    t0 = time.time() - 10.0
    if attack == "restart_1e308":  # a numerical rejection, then the restart sample
        send(y_pub, rospy.Time.from_sec(t0), Y)
        send(u_pub, rospy.Time.from_sec(t0), U)
        send(y_pub, rospy.Time.from_sec(t0 + H), [1e308, -1e308])
        send(y_pub, rospy.Time.from_sec(t0 + 2 * H), [1e308, -1e308])
        t_end = valid(t0 + 3 * H)
    elif attack == "reinit_1e160":
        reinit = rospy.ServiceProxy("/reset_uio/reinitialize", Reinitialize)
        for req in ({"x_hat0": [1e160] * 3}, {"box_lower": [-5.0, -5.0, 10.0], "box_upper": [-5.0, 1e160, 10.0]}):
            stats["inputs"] += 1
            res = reinit(**req)
            counts["rejected reinitialize_refused"] = str(int(counts.get("rejected reinitialize_refused", "0")) + (not res.success))
            print("reinitialize %s: success %s, %s" % (req, res.success, res.message))
        t_end = valid(t0)
    elif attack == "y_1e300":
        send(y_pub, rospy.Time.from_sec(t0), Y)
        for k in range(1, 4):
            send(u_pub, rospy.Time.from_sec(t0 + (k - 1) * H), U)
            send(y_pub, rospy.Time.from_sec(t0 + k * H), [1e300, 1e300])
        t_end = valid(t0 + 4 * H)
    elif attack == "reconfigure_floor_inf":  # both in range, kappa trace(P Sigma) overflows
        from dynamic_reconfigure.client import Client
        client = Client("/reset_uio", timeout=10)
        t_end = valid(t0, 100)
        for change in ({"noise_sigma": 0.0, "reset_floor_kappa": 1e300}, {"noise_sigma": 1e5},
                       {"noise_sigma": 0.0}, {"reset_floor_kappa": 1.0, "noise_sigma": 1.0},
                       {"reset_floor_kappa": 1e308}, {"reset_floor_kappa": 1.0, "noise_sigma": 0.05}):
            stats["inputs"] += 1
            got = client.update_configuration(change)
            print("reconfigure %s -> noise_sigma %s, reset_floor_kappa %s" % (change, got["noise_sigma"],
                                                                             got["reset_floor_kappa"]))
        res = rospy.ServiceProxy("/reset_uio/reinitialize", Reinitialize)()
        stats["inputs"] += 1
        print("reinitialize after: success %s, %s" % (res.success, res.message))
        t_end = valid(t_end)
    elif attack == "reinit_flood":  # ~reinitialize as fast as the service answers, for 3 s
        reinit = rospy.ServiceProxy("/reset_uio/reinitialize", Reinitialize)
        flood_start = time.time()
        log_lines[:] = []
        while time.time() < flood_start + 3.0:
            reinit()
            stats["inputs"] += 1
        t_end = valid(t0)
    elif attack == "clock_two_sources":  # sim time: two /clock publishers, one 10 s behind, interleaved
        if not clock_pub:
            sys.exit("clock_two_sources needs /use_sim_time true")
        log_lines[:] = []
        t = 100.0
        for k in range(300):
            t = 100.0 + k * H
            clock(t)
            send(u_pub, rospy.Time.from_sec(t), U)
            send(y_pub, rospy.Time.from_sec(t), Y)
            clock(t - 10.0)  # the second source
            time.sleep(0.01)
        clock(t)
        t_end = valid(t + H)
    else:
        sys.exit("unknown attack " + attack)
attack_seconds = max(time.time() - (log_lines[0] if log_lines else time.time()), 1.0)
refused = counts.get("rejected reinitialize_refused")
for k in range(300):  # drain; under sim time the clock runs on (diagnostics are on ROS time)
    clock(t_end + k * H)
    time.sleep(0.01)
if refused:  # the diagnostics callback replaces counts: keep the service's own tally
    counts["rejected reinitialize_refused"] = refused
counted = ",".join("%s:%s" % (key[len("rejected "):], v) for key, v in sorted(counts.items())
                   if key.startswith("rejected ") and v not in ("0", ""))
counted += ("," if counted else "") + "log_lines_per_s:%.2f" % (len(log_lines) / attack_seconds)
print("attack=%s inputs=%d checked=%d non_finite=%d estimates=%d max_abs=%.3g counted=%s"
      % (attack, stats["inputs"], stats["checked"], stats["non_finite"], stats["estimates"], stats["max_abs"],
         counted or "-"))
