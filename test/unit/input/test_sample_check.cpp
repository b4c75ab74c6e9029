// The one sample check (sample_check.h): the order of the rules, each reason with its
// detail, the held u that stands for 0 when B = 0, a u message on its own, and the bound
// with the auto note; the estimator and the Kalman filter give the same answer on the same
// bad samples (one check behind both).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "paper_fixture.h"
#include "reset_uio/core/baselines/augmented_kalman.h"
#include "reset_uio/core/input/sample_check.h"
#include "reset_uio/core/runtime/sampled_estimator.h"

namespace reset_uio {
namespace {

const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

Sample sample(double t, Vector u, Vector y) { return Sample{t, std::move(u), std::move(y)}; }
Vector vec(std::initializer_list<double> v) {
  Vector out(static_cast<long>(v.size()));
  long i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

SampleRules flowing() {  // y of 2, after t = 1, u held of 1 needed, bounds 100
  SampleRules r;
  r.p = 2;
  r.y_bound = 100.0;
  r.after = 1.0;
  r.input = SampleRules::Input::kHeld;
  r.q = 1;
  r.input_needed = true;
  r.u_bound = 100.0;
  return r;
}

RejectReason reasonOf(const Sample& s, const SampleRules& r) {
  const auto bad = checkSample(s, r);
  return bad ? bad->reason : RejectReason::kNone;
}

TEST(SampleCheck, AcceptsAGoodSampleAndChecksInOrder) {
  const SampleRules r = flowing();
  EXPECT_FALSE(checkSample(sample(2.0, vec({1}), vec({1, 2})), r));
  // Several faults at once: the first rule in the documented order wins.
  EXPECT_EQ(reasonOf(sample(kNan, vec({kNan}), vec({1})), r), RejectReason::kStampNonFinite);
  EXPECT_EQ(reasonOf(sample(0.5, vec({kNan}), vec({1})), r), RejectReason::kOutputSize);
  EXPECT_EQ(reasonOf(sample(0.5, vec({kNan}), vec({kNan, 1})), r), RejectReason::kOutputNonFinite);
  EXPECT_EQ(reasonOf(sample(0.5, vec({kNan}), vec({1e3, 1})), r), RejectReason::kOutputTooLarge);
  EXPECT_EQ(reasonOf(sample(0.5, vec({kNan}), vec({1, 1})), r), RejectReason::kStampNotIncreasing);
  EXPECT_EQ(reasonOf(sample(1.0, vec({1}), vec({1, 1})), r), RejectReason::kStampNotIncreasing);  // equal
  EXPECT_EQ(reasonOf(sample(2.0, Vector(), vec({1, 1})), r), RejectReason::kInputMissing);
  EXPECT_EQ(reasonOf(sample(2.0, vec({1, 2}), vec({1, 1})), r), RejectReason::kInputSize);
  EXPECT_EQ(reasonOf(sample(2.0, vec({kInf}), vec({1, 1})), r), RejectReason::kInputNonFinite);
  EXPECT_EQ(reasonOf(sample(2.0, vec({-1e3}), vec({1, 1})), r), RejectReason::kInputTooLarge);
}

TEST(SampleCheck, DetailsNameWhatAndHowMuch) {
  SampleRules r = flowing();
  EXPECT_EQ(checkSample(sample(2.0, vec({1}), vec({1, 2, 3})), r)->detail, "y has 3 entries, expected 2");
  EXPECT_EQ(checkSample(sample(2.0, vec({1, 2}), vec({1, 2})), r)->detail, "u has 2 entries, expected 1");
  EXPECT_EQ(checkSample(sample(0.5, vec({1}), vec({1, 2})), r)->detail,
            "stamp 0.5 s is not after the last accepted 1 s");
  EXPECT_EQ(checkSample(sample(2.0, vec({1}), vec({1, 250})), r)->detail,
            "y[1] = 250 is beyond max_abs_value = 100");
  r.bound_auto = true;
  EXPECT_EQ(checkSample(sample(2.0, vec({250}), vec({1, 2})), r)->detail,
            "u[0] = 250 is beyond max_abs_value = 100 (auto: 1e6 x the box's scale or the last accepted sample's)");
  EXPECT_EQ(checkSample(sample(2.0, Vector(), vec({1, 2})), r)->detail, "no u held over the interval (B != 0)");
  EXPECT_EQ(toString(RejectReason::kInputTooLarge), std::string("input_too_large"));
}

TEST(SampleCheck, HeldInputMayBeEmptyWithoutBAndIsUncheckedAtAStart) {
  SampleRules r = flowing();
  r.input_needed = false;  // B = 0: an empty u stands for 0
  EXPECT_FALSE(checkSample(sample(2.0, Vector(), vec({1, 2})), r));
  EXPECT_EQ(reasonOf(sample(2.0, vec({1, 2}), vec({1, 2})), r), RejectReason::kInputSize);  // a given u still must fit
  r.input = SampleRules::Input::kUnchecked;  // a (re)start: u unused
  EXPECT_FALSE(checkSample(sample(2.0, vec({kNan, 1, 2}), vec({1, 2})), r));
  r.after.reset();  // no sample accepted yet: any finite stamp
  EXPECT_FALSE(checkSample(sample(-5.0, Vector(), vec({1, 2})), r));
}

TEST(SampleCheck, AnInputMessageNeedsQEntriesEvenWhenEmpty) {
  const SampleRules r = SampleRules::inputMessage(2);
  EXPECT_FALSE(checkSample(sample(3.0, vec({1, 2}), Vector()), r));  // no y to check
  EXPECT_EQ(checkSample(sample(3.0, Vector(), Vector()), r)->detail, "u has 0 entries, expected 2");
  EXPECT_EQ(reasonOf(sample(3.0, vec({1, kNan}), Vector()), r), RejectReason::kInputNonFinite);
  EXPECT_EQ(reasonOf(sample(kInf, vec({1, 2}), Vector()), r), RejectReason::kStampNonFinite);
  EXPECT_FALSE(checkSample(sample(3.0, Vector(), Vector()), SampleRules::inputMessage(0)));  // q = 0
}

// One check behind both consumers: the same bad samples, the same reasons and details.
TEST(SampleCheck, EstimatorAndKalmanFilterRejectAlike) {
  const ObserverConfig config = test::paperObserver();
  EstimatorOptions o = test::paperOptions();
  o.max_abs_value = kInf;  // the filter has no magnitude bound
  SampledEstimator estimator(config, o);
  AugmentedKalman filter(config.plant, AugmentedKalmanOptions{});
  filter.reset(Vector::Zero(3), Matrix::Identity(3, 3));
  const Vector y0 = config.plant.C * (Vector(3) << -5, -5, 10).finished();
  ASSERT_EQ(estimator.process(sample(0.0, Vector(), y0)).status, SampleStatus::kInitialized);
  ASSERT_EQ(filter.step(sample(0.0, Vector(), y0)).status, SampleStatus::kInitialized);
  for (const Sample& bad : {sample(kNan, vec({0}), y0), sample(0.01, vec({0}), vec({1})),
                            sample(0.01, vec({0}), vec({kNan, 1})), sample(0.0, vec({0}), y0),
                            sample(0.01, Vector(), y0), sample(0.01, vec({1, 2}), y0),
                            sample(0.01, vec({kInf}), y0)}) {
    const EstimatorStep a = estimator.process(bad);
    const FilterStep b = filter.step(bad);
    EXPECT_EQ(a.status, SampleStatus::kRejected);
    EXPECT_EQ(b.status, SampleStatus::kRejected);
    EXPECT_EQ(a.reason, b.reason) << a.detail;
    EXPECT_EQ(a.detail, b.detail);
  }
  EXPECT_EQ(estimator.process(sample(0.01, vec({0}), y0)).status, SampleStatus::kFlowed);  // state untouched
  EXPECT_EQ(filter.step(sample(0.01, vec({0}), y0)).status, SampleStatus::kFlowed);
}

}  // namespace
}  // namespace reset_uio
