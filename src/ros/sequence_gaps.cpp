#include "reset_uio/ros/sequence_gaps.h"

namespace reset_uio::ros_io {

long SequenceGaps::observe(const std::string& publisher, uint32_t seq) {
  const auto [it, first] = last_.try_emplace(publisher, seq);
  if (first) return 0;
  const uint32_t step = seq - it->second;  // modulo 2^32: 4294967295 → 0 is a step of 1
  it->second = seq;
  if (step == 0 || step >= (uint32_t{1} << 31)) return 0;  // repeated or went back: a restart
  dropped_ += step - 1;
  return step - 1;
}

}  // namespace reset_uio::ros_io
