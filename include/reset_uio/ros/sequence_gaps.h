#pragma once
// Samples lost before they reach the node's callback — roscpp's subscriber queue overflowing
// under load, a publisher's outgoing queue, a lossy relay — leave a hole in header.seq,
// which roscpp's Publication numbers 0, 1, 2, ... per publisher for every message it sends
// (rosbag play too, across --loop passes). SequenceGaps counts those holes per publisher
// (MessageEvent::getPublisherName): seq = last + d with 1 < d < 2^31 counts d - 1 dropped; a seq that does not
// advance (a restarted publisher, a publisher that always sends 0) restarts that publisher's
// count without counting anything. ROS-free; the node feeds it in onYEvent.
#include <cstdint>
#include <map>
#include <string>

namespace reset_uio::ros_io {

class SequenceGaps {
 public:
  // The number of samples missing just before this one (0 for the first of a publisher).
  long observe(const std::string& publisher, uint32_t seq);
  long dropped() const { return dropped_; }

 private:
  std::map<std::string, uint32_t> last_;
  long dropped_ = 0;
};

}  // namespace reset_uio::ros_io
