// The hardening of stamps, restarts and magnitudes: the stamps, restarts and magnitudes a hostile publisher used to crash,
// wedge or poison the node with, on the core classes the node runs (checkStamp,
// SampledEstimator, KalmanBaselines). Each test fails on the code before the fix.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "paper_fixture.h"
#include "reset_uio/core/io/estimator_options_io.h"
#include "reset_uio/core/baselines/kalman_baselines.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/input/stamp_check.h"
#include "reset_uio/core/input/value_bound.h"

namespace reset_uio {
namespace {

using test::expectErrorNaming;
using test::paperObserver;
using test::paperOptions;

const double kInf = std::numeric_limits<double>::infinity();
const Vector kY = (Vector(2) << -5.0, 10.0).finished();  // y(0) of the paper's x(0)
const Vector kU = Vector::Zero(1);

Vector pair(double a, double b) { return (Vector(2) << a, b).finished(); }

bool allFinite(const SampledEstimator& est) {
  return est.estimate().allFinite() && est.baselineEstimate().allFinite() &&
         est.supervisor().vertices().allFinite() && est.supervisor().lyapunov().allFinite();
}

// The largest stamp: the stamp (2^32 - 1 s, 999999999 ns) is 4294967296.0 s as a double; ros::Time(double)
// threw on it. Refused whatever the clock and max_future say; the last representable second is not.
TEST(StampCheck, RefusesStampsBeyondRosTimeWhateverMaxFuture) {
  const double last = 4294967295.0 + 999999999e-9;
  EXPECT_EQ(last, 4294967296.0);  // the rounding that made ros::Time(t) throw
  for (double now : {0.0, 100.0, 4294967295.0}) {
    const auto bad = checkStamp(last, now, 1e300);
    ASSERT_TRUE(bad.has_value()) << now;
    EXPECT_EQ(bad->reason, RejectReason::kStampInFuture);
    EXPECT_NE(bad->detail.find("ros::Time"), std::string::npos) << bad->detail;
  }
  EXPECT_FALSE(checkStamp(kMaxStampSeconds, kMaxStampSeconds - 0.25, 0.5).has_value());
  EXPECT_TRUE(checkStamp(std::nan(""), 0.0, 0.5).has_value());
}

// A far-future stamp: ROS time 0 (use_sim_time before /clock) is a clock like any other: a stamp more than
// max_future ahead of it is refused (it used to be trusted), one within it is taken.
TEST(StampCheck, RosTimeZeroIsAClockToo) {
  const auto bad = checkStamp(1e9, 0.0, 0.5);
  ASSERT_TRUE(bad.has_value());
  EXPECT_NE(bad->detail.find("no /clock yet"), std::string::npos) << bad->detail;
  EXPECT_FALSE(checkStamp(0.5, 0.0, 0.5).has_value());
  EXPECT_TRUE(checkStamp(0.5 + 1e-9, 0.0, 0.5).has_value());
  EXPECT_FALSE(checkStamp(100.2, 100.0, 0.5).has_value());
  EXPECT_TRUE(checkStamp(100.6, 100.0, 0.5).has_value());
}

// The far-future stamp end to end as the node runs it: one y stamped 1e9 s at ROS time 0, then 300 valid y
// at 100 Hz from clock 100 s. Before the fix: 1e9 accepted, all 300 stamp_not_increasing.
TEST(StampCheck, OneFarFutureStampAtClockZeroDoesNotWedgeTheEstimator) {
  SampledEstimator est(paperObserver(), paperOptions());
  int accepted = 0, not_increasing = 0;
  auto feed = [&](double t, double now) {
    if (checkStamp(t, now, 0.5)) return;
    const EstimatorStep step = est.process({t, kU, kY});
    accepted += step.status != SampleStatus::kRejected;
    not_increasing += step.reason == RejectReason::kStampNotIncreasing;
  };
  feed(1e9, 0.0);
  EXPECT_FALSE(est.initialized());
  for (int k = 0; k < 300; ++k) feed(100.0 + k * 0.01, 100.0 + k * 0.01);
  EXPECT_EQ(accepted, 300);
  EXPECT_EQ(not_increasing, 0);
  EXPECT_NEAR(est.lastTime(), 102.99, 1e-9);
}

// A numerical rejection, as the attack produced it: the bound off, y = [1e308, -1e308] after a
// start at y = [-5, 10] flows Z past DBL_MAX.
SampledEstimator boundOffAfterNumerical() {
  EstimatorOptions o = paperOptions();
  o.max_abs_value = kInf;
  SampledEstimator est(paperObserver(), o);
  EXPECT_EQ(est.process({0.0, kU, kY}).status, SampleStatus::kInitialized);
  EXPECT_EQ(est.process({0.01, kU, pair(1e308, -1e308)}).reason, RejectReason::kNumerical);
  return est;
}

// A restart that overflows: the restart right after a numerical rejection had no finiteness check: y(0) =
// [1e308, -1e308] gave Z(0) = x̂(0) - E y(0) = Inf and x̂ = NaN, published as accepted.
TEST(SampledEstimatorRestart, ANonFiniteRestartIsRejectedAndTheEstimateKept) {
  SampledEstimator est = boundOffAfterNumerical();
  const Vector before = est.estimate(), base_before = est.baselineEstimate();
  const EstimatorStep step = est.process({0.02, kU, pair(1e308, -1e308)});
  EXPECT_EQ(step.status, SampleStatus::kRejected);
  EXPECT_EQ(step.reason, RejectReason::kNumerical);
  EXPECT_NE(step.detail.find("restart"), std::string::npos) << step.detail;  // start()'s own check
  EXPECT_TRUE(allFinite(est));
  EXPECT_EQ(est.estimate(), before);
  EXPECT_EQ(est.baselineEstimate(), base_before);
  // the restart is still pending: the next good y restarts at x̂(0) = 0 (paperOptions)
  EXPECT_EQ(est.process({0.03, kU, kY}).status, SampleStatus::kInitialized);
  EXPECT_TRUE(allFinite(est));
  EXPECT_LT(est.estimate().cwiseAbs().maxCoeff(), 1e-12);  // x̂ = Z(0) + E y(0) = x̂(0) = 0
}

// The overflowing restart for the Kalman baselines on the same samples: they never see the refused restart
// and run on from the next accepted one with finite estimates.
TEST(SampledEstimatorRestart, KalmanBaselinesStayFiniteOnTheSameStream) {
  EstimatorOptions o = paperOptions();
  o.max_abs_value = kInf;
  SampledEstimator est(paperObserver(), o);
  KalmanOptions k;
  k.mode = KalmanMode::kBoth;
  KalmanBaselines kalman(paperObserver().plant, k, 0.0);
  const Sample stream[] = {{0.0, kU, kY}, {0.01, kU, pair(1e308, -1e308)}, {0.02, kU, pair(1e308, -1e308)},
                           {0.03, kU, kY}, {0.04, kU, kY}};
  for (const Sample& s : stream) {
    const EstimatorStep step = est.process(s);
    kalman.follow(est, s, step);
    EXPECT_TRUE(kalman.augmented()->estimate().allFinite()) << s.t;
    EXPECT_TRUE(kalman.gdm()->estimate().allFinite()) << s.t;
    EXPECT_TRUE(allFinite(est)) << s.t;
  }
  EXPECT_TRUE(kalman.augmented()->initialized());
  EXPECT_NEAR(kalman.augmented()->lastTime(), 0.04, 1e-12);
}

// Huge values, the auto bound of value_bound.h on the paper's box: b = (5, 5, 10), |C| b = (5, 10),
// S = 10, M = 1e6 S = 1e7.
TEST(MaxAbsValue, AutoIsAMillionTimesTheBoxScale) {
  EXPECT_DOUBLE_EQ(designValueScale(paperObserver().plant.C, paperOptions().box_lower, paperOptions().box_upper), 10.0);
  SampledEstimator est(paperObserver(), paperOptions());
  EXPECT_DOUBLE_EQ(est.maxAbsValue(), 1e7);
  // a box of 1e-3 still allows 1e6 (S ≥ 1)
  EXPECT_DOUBLE_EQ(designValueScale(paperObserver().plant.C, Vector::Constant(3, -1e-3), Vector::Constant(3, 1e-3)), 1.0);
  // the ceiling 1e100: a box of 1e95 needs a number
  EstimatorOptions huge = paperOptions();
  huge.box_lower = Vector::Constant(3, -1e95);
  huge.box_upper = Vector::Constant(3, 1e95);
  expectErrorNaming("initial_state_box", [&] { SampledEstimator e(paperObserver(), huge); });
  huge.max_abs_value = 1e96;
  EXPECT_DOUBLE_EQ(SampledEstimator(paperObserver(), huge).maxAbsValue(), 1e96);
}

// Huge values: |v| ≈ 1e160 in x_hat0, the box or ~reinitialize: refused naming the field, nothing changed.
TEST(MaxAbsValue, HugeXHat0AndBoxesAreRefusedNamingTheField) {
  EstimatorOptions o = paperOptions();
  o.x_hat0 = Vector::Constant(3, 1e160);
  expectErrorNaming("x_hat0", [&] { SampledEstimator e(paperObserver(), o); });
  o = paperOptions();
  o.max_abs_value = 100.0;
  o.box_upper(1) = 101.0;
  expectErrorNaming("initial_state_box/upper", [&] { SampledEstimator e(paperObserver(), o); });
  o.box_upper(1) = 100.0;
  o.box_lower(0) = -1e160;
  expectErrorNaming("initial_state_box/lower", [&] { SampledEstimator e(paperObserver(), o); });

  SampledEstimator est(paperObserver(), paperOptions());
  ASSERT_EQ(est.process({0.0, kU, kY}).status, SampleStatus::kInitialized);
  expectErrorNaming("x_hat0", [&] { est.reinitialize(Vector::Constant(3, 1e160)); });
  expectErrorNaming("initial_state_box/upper",
                    [&] { est.reinitialize(Vector(), Vector::Constant(3, -1.0), Vector::Constant(3, 1e160)); });
  expectErrorNaming("x_hat0", [&] { est.reinitialize(Vector::Constant(3, 1.1e7)); });  // M = 1e7
  EXPECT_EQ(est.options().x_hat0, Vector::Zero(3));
  EXPECT_EQ(est.process({0.01, kU, kY}).status, SampleStatus::kFlowed);  // no restart pending
  est.reinitialize(Vector::Constant(3, 9e6));  // within M
  EXPECT_EQ(est.process({0.02, kU, kY}).status, SampleStatus::kInitialized);
  EXPECT_TRUE(allFinite(est));
}

// Huge values: three y of [1e300, 1e300] were accepted (both estimates ~1e300 for minutes,
// diagnostics OK). Now output_too_large, the estimates untouched; u likewise input_too_large.
TEST(MaxAbsValue, HugeSamplesAreRejectedWithACountedReason) {
  SampledEstimator est(paperObserver(), paperOptions());
  ASSERT_EQ(est.process({0.0, kU, kY}).status, SampleStatus::kInitialized);
  const Vector before = est.estimate(), base_before = est.baselineEstimate();
  for (int k = 1; k <= 3; ++k) {
    const EstimatorStep step = est.process({0.01 * k, kU, pair(1e300, 1e300)});
    EXPECT_EQ(step.reason, RejectReason::kOutputTooLarge);
    EXPECT_NE(step.detail.find("max_abs_value"), std::string::npos) << step.detail;
  }
  EXPECT_EQ(est.estimate(), before);
  EXPECT_EQ(est.baselineEstimate(), base_before);
  EXPECT_EQ(est.process({0.04, Vector::Constant(1, 1e300), kY}).reason, RejectReason::kInputTooLarge);
  EXPECT_EQ(est.process({0.04, kU, kY}).status, SampleStatus::kFlowed);
  EXPECT_LT((est.estimate() - before).cwiseAbs().maxCoeff(), 1.0);
  // the boundary: M = 1e7 (auto) against y_last = [-5, 10]: 1e6 × 10 = 1e7 as well
  EXPECT_EQ(est.process({0.05, kU, pair(1e7, 10.0)}).status, SampleStatus::kFlowed);
  EXPECT_EQ(est.process({0.06, kU, pair(-5.0, -1.0000001e13)}).reason, RejectReason::kOutputTooLarge);
  // a first sample (a start) is held to M itself
  SampledEstimator fresh(paperObserver(), paperOptions());
  EXPECT_EQ(fresh.process({0.0, kU, pair(1.01e7, 0.0)}).reason, RejectReason::kOutputTooLarge);
  EXPECT_FALSE(fresh.initialized());
}

// Huge values, "and of the recent outputs": an output growing 10x per sample is followed to
// 1e6 × its last value, never beyond kMaxAutoValue; a given number is a fixed bound.
TEST(MaxAbsValue, AutoFollowsGrowingOutputsUpToTheCeiling) {
  SampledEstimator est(paperObserver(), paperOptions());
  ASSERT_EQ(est.process({0.0, kU, kY}).status, SampleStatus::kInitialized);
  int k = 1;
  for (double y = 100.0; y <= 1e99; y *= 10.0, ++k)
    ASSERT_NE(est.process({0.001 * k, kU, pair(-5.0, y)}).status, SampleStatus::kRejected) << y;
  EXPECT_EQ(est.process({0.001 * k, kU, pair(-5.0, 1.01e100)}).reason, RejectReason::kOutputTooLarge);

  EstimatorOptions o = paperOptions();
  o.max_abs_value = 20.0;
  SampledEstimator fixed(paperObserver(), o);
  ASSERT_EQ(fixed.process({0.0, kU, kY}).status, SampleStatus::kInitialized);
  EXPECT_EQ(fixed.process({0.01, kU, pair(-5.0, 20.0)}).status, SampleStatus::kFlowed);
  EXPECT_EQ(fixed.process({0.02, kU, pair(-5.0, 20.5)}).reason, RejectReason::kOutputTooLarge);
}

TEST(MaxAbsValue, ParsedAsAutoOrAPositiveNumber) {
  auto parse = [](const std::string& extra) {
    return parseEstimatorOptions(
        YAML::Load("{x_hat0: [0, 0, 0], initial_state_box: {lower: [-5, -5, 10], upper: [-5, 5, 10]}" + extra + "}"),
        3, "~");
  };
  EXPECT_FALSE(parse("").max_abs_value.has_value());
  EXPECT_FALSE(parse(", max_abs_value: auto").max_abs_value.has_value());
  EXPECT_EQ(parse(", max_abs_value: 1e4").max_abs_value, 1e4);
  for (const char* bad : {", max_abs_value: 0", ", max_abs_value: -1", ", max_abs_value: .nan", ", max_abs_value: big"})
    expectErrorNaming("max_abs_value", [&] { parse(bad); });
}

}  // namespace
}  // namespace reset_uio
