// SequenceGaps (sequence_gaps.h): holes in header.seq counted per publisher, a seq that
// does not advance restarts the count, the 2^32 wrap is one step.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "reset_uio/ros/sequence_gaps.h"

namespace reset_uio::ros_io {
namespace {

TEST(SequenceGaps, HolesAreCountedPerPublisher) {
  SequenceGaps gaps;
  EXPECT_EQ(gaps.observe("/plant", 17), 0);  // the first of a publisher: nothing to compare
  EXPECT_EQ(gaps.observe("/plant", 18), 0);
  EXPECT_EQ(gaps.observe("/plant", 22), 3);  // 19, 20, 21 lost
  EXPECT_EQ(gaps.observe("/other", 5), 0);   // its own sequence
  EXPECT_EQ(gaps.observe("/plant", 23), 0);
  EXPECT_EQ(gaps.observe("/other", 7), 1);
  EXPECT_EQ(gaps.dropped(), 4);
}

TEST(SequenceGaps, RestartsRepeatsAndWrapCountNothing) {
  SequenceGaps gaps;
  const uint32_t top = std::numeric_limits<uint32_t>::max();
  gaps.observe("/p", top - 1);
  EXPECT_EQ(gaps.observe("/p", top), 0);
  EXPECT_EQ(gaps.observe("/p", 0), 0);      // the wrap: one step
  EXPECT_EQ(gaps.observe("/p", 2), 1);
  EXPECT_EQ(gaps.observe("/p", 2), 0);      // repeated (a publisher that sends one seq)
  EXPECT_EQ(gaps.observe("/p", 0), 0);      // went back: a restarted publisher
  EXPECT_EQ(gaps.observe("/p", 1), 0);      // counted from its new start
  EXPECT_EQ(gaps.observe("/p", 11), 9);
  EXPECT_EQ(gaps.dropped(), 10);
  // a publisher whose seq is always 0 (it never sets one) never counts
  SequenceGaps zeros;
  for (int k = 0; k < 5; ++k) EXPECT_EQ(zeros.observe("", 0), 0);
  EXPECT_EQ(zeros.dropped(), 0);
}

}  // namespace
}  // namespace reset_uio::ros_io
