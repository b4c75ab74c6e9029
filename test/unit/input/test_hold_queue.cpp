// HoldQueue (hold_queue.h): the one hold-until-ready-or-timeout queue behind the u/y wait
// and the y-source assembly: order, the ready rule, timeout, cap, flush, deadlines.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "reset_uio/core/input/hold_queue.h"

namespace reset_uio {
namespace {

struct AtLeast {  // ready once `level` reached the item
  double level = 0.0;
  bool ready(double item) const { return item <= level; }
};
using Queue = HoldQueue<double, AtLeast>;

std::vector<double> items(const Queue::Out& out) {
  std::vector<double> v;
  for (const auto& r : out) v.push_back(r.item);
  return v;
}

TEST(HoldQueue, ReadyItemsLeaveAtOnceInOrderAndAWaitingOneHoldsThoseBehind) {
  Queue q(AtLeast{1.0}, 0.05, 100);
  Queue::Out out;
  q.push(1.0, 10.0, out);  // ready
  q.push(2.0, 10.0, out);  // waits
  q.push(0.5, 10.001, out);  // ready itself, but behind 2.0
  EXPECT_EQ(items(out), std::vector<double>({1.0}));
  EXPECT_EQ(out[0].reason, ReleaseReason::kReady);
  EXPECT_FALSE(out[0].late());
  EXPECT_EQ(q.size(), 2u);
  EXPECT_DOUBLE_EQ(q.nextDeadline().value_or(-1.0), 10.05);
  out.clear();
  q.rule().level = 2.0;
  q.release(10.02, out);
  EXPECT_EQ(items(out), std::vector<double>({2.0, 0.5}));
  EXPECT_NEAR(out[0].waited, 0.02, 1e-12);
  EXPECT_NEAR(out[1].waited, 0.019, 1e-12);
  EXPECT_FALSE(q.nextDeadline().has_value());
}

TEST(HoldQueue, TimeoutCapAndFlushReleaseLate) {
  Queue q(AtLeast{0.0}, 0.05, 2);
  Queue::Out out;
  q.push(1.0, 0.0, out);
  q.push(2.0, 0.01, out);
  q.push(3.0, 0.02, out);  // the cap: the oldest goes
  ASSERT_EQ(items(out), std::vector<double>({1.0}));
  EXPECT_EQ(out[0].reason, ReleaseReason::kQueueFull);
  out.clear();
  q.release(0.0599, out);  // 2.0 arrived at 0.01: not yet
  EXPECT_TRUE(out.empty());
  q.release(0.061, out);
  ASSERT_EQ(items(out), std::vector<double>({2.0}));
  EXPECT_EQ(out[0].reason, ReleaseReason::kTimeout);
  EXPECT_NEAR(out[0].waited, 0.051, 1e-12);
  out.clear();
  q.flush(0.03, out);
  ASSERT_EQ(items(out), std::vector<double>({3.0}));
  EXPECT_EQ(out[0].reason, ReleaseReason::kFlushed);
  EXPECT_TRUE(out[0].late());
  EXPECT_STREQ(toString(ReleaseReason::kQueueFull), "queue_full");
  EXPECT_STREQ(toString(ReleaseReason::kFlushed), "flushed");
}

TEST(HoldQueue, ZeroOrBadTimeoutAndANanClockReleaseAtOnce) {
  for (const double timeout : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    Queue q(AtLeast{0.0}, timeout, 10);
    Queue::Out out;
    q.push(1.0, 5.0, out);
    ASSERT_EQ(out.size(), 1u) << timeout;
    EXPECT_EQ(out[0].reason, ReleaseReason::kTimeout);
  }
  Queue q(AtLeast{0.0}, 1.0, 10);
  Queue::Out out;
  q.push(1.0, std::numeric_limits<double>::quiet_NaN(), out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].waited, 0.0);
}

}  // namespace
}  // namespace reset_uio
