// ArrivalStamps (arrival_stamp.h): the stamp of a sample without one is strictly increasing,
// also when many arrive within one /clock step of sim time.
#include <gtest/gtest.h>

#include "reset_uio/core/input/arrival_stamp.h"
#include "reset_uio/core/input/held_input.h"

namespace reset_uio {
namespace {

TEST(ArrivalStamps, UnderWallTimeTheStampIsTheRosTime) {
  ArrivalStamps a;
  EXPECT_EQ(a.stamp(100.0, 5.0), 100.0);
  EXPECT_EQ(a.stamp(100.02, 5.02), 100.02);
  EXPECT_EQ(a.stamp(100.5, 5.03), 100.5);  // ROS time is the reference, not the steady clock
}

TEST(ArrivalStamps, ArrivalsWithinOneClockStepGetTheSteadyOffset) {
  // 20 Hz /clock, u at 100 Hz: five arrivals per ROS time. The old stamp (ROS time) gave
  // four duplicates out of five, refused as input_stamp_not_increasing by HeldInput.
  ArrivalStamps a;
  HeldInput held;
  int refused = 0, refused_before = 0;
  double last_ros = -1.0;
  for (int k = 0; k < 500; ++k) {
    const double steady = 7.0 + 0.01 * k, ros = 1.0 + 0.05 * (k / 5);  // ROS time in 50 ms steps
    const double t = a.stamp(ros, steady);
    EXPECT_GE(t, ros);
    EXPECT_LT(t, ros + 0.05);  // inside the clock step it arrived in
    if (!held.push(t, Vector::Zero(1))) ++refused;
    if (!(ros > last_ros)) ++refused_before;
    last_ros = ros;
  }
  EXPECT_EQ(refused, 0);
  EXPECT_EQ(refused_before, 400);  // the 400 of 500 the old stamp lost
  ArrivalStamps b;
  EXPECT_DOUBLE_EQ(b.stamp(2.0, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(b.stamp(2.0, 1.01), 2.01);
  EXPECT_DOUBLE_EQ(b.stamp(2.05, 1.02), 2.05);  // a new /clock step: anchored on it
}

TEST(ArrivalStamps, StrictlyIncreasingWhenSimTimeIsSlowAndStartsOverWhenItGoesBack) {
  ArrivalStamps a;
  const double t0 = a.stamp(10.0, 0.0);
  const double t1 = a.stamp(10.0, 0.2);  // 0.2 s of steady time, ROS time still 10 (slow sim)
  const double t2 = a.stamp(10.1, 0.3);  // the next step lies before t1: t1 + 1 µs
  const double t3 = a.stamp(10.1, 0.3);  // the same instant twice
  EXPECT_EQ(t0, 10.0);
  EXPECT_DOUBLE_EQ(t1, 10.2);
  EXPECT_DOUBLE_EQ(t2, t1 + kMinArrivalStep);
  EXPECT_DOUBLE_EQ(t3, t2 + kMinArrivalStep);
  EXPECT_EQ(a.stamp(3.0, 0.4), 3.0);  // ROS time went back (a looping bag): a new time line
}

}  // namespace
}  // namespace reset_uio
