"""The key/value pairs of one status of a raw diagnostic_msgs/DiagnosticArray (rospy.AnyMsg):
this machine has no python diagnostic_msgs, so the message is read by hand."""
import struct


def status_values(raw, name_part):
    """{key: value} of the first status whose name contains name_part, or None."""
    b, o = raw._buff, 12  # header: seq, stamp (8 bytes) ...

    def string():
        nonlocal o
        size, = struct.unpack_from("<I", b, o)
        o += 4 + size
        return b[o - size:o].decode()

    string()  # ... header.frame_id
    count, = struct.unpack_from("<I", b, o)
    o += 4
    found = None
    for _ in range(count):
        o += 1  # level
        name = string()
        string()  # message
        string()  # hardware_id
        values, = struct.unpack_from("<I", b, o)
        o += 4
        kv = dict((string(), string()) for _ in range(values))
        if found is None and name_part in name:
            found = kv
    return found
