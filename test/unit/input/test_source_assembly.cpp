// SourceAssembler (source_assembly.h): y from several sources by the trigger rule (zero-order
// hold of the others, waiting for their sample at the trigger's stamp), u by the update rule.
#include <gtest/gtest.h>

#include <cmath>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/input/source_assembly.h"

namespace reset_uio {
namespace {

Vector v1(double a) { return Vector::Constant(1, a); }
Vector v2(double a, double b) { return (Vector(2) << a, b).finished(); }

// trigger (source 0, 1 entry) + a 2-entry source
SourceAssembler twoSources(double timeout = 0.05, std::size_t max_samples = kDefaultSourceSamples) {
  return SourceAssembler({{1, true}, {2, true}}, AssemblyRule::kTrigger, 0, timeout, max_samples);
}

TEST(SourceAssembly, SharedStampsGiveTheSameSampleInEitherArrivalOrder) {
  SourceAssembler first_trigger = twoSources(), first_other = twoSources();
  first_trigger.add(0, 1.0, v1(10), 0.0);
  EXPECT_TRUE(first_trigger.poll(0.001).empty());  // waits for source 1's sample at t = 1
  first_trigger.add(1, 1.0, v2(20, 30), 0.002);
  first_other.add(1, 1.0, v2(20, 30), 0.0);
  first_other.add(0, 1.0, v1(10), 0.001);
  for (SourceAssembler* a : {&first_trigger, &first_other}) {
    const std::vector<AssembledSample> out = a->poll(0.003);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].t, 1.0);
    EXPECT_EQ(out[0].status, AssembledStatus::kComplete);
    EXPECT_EQ(out[0].value, (Vector(3) << 10, 20, 30).finished());
  }
}

TEST(SourceAssembly, HoldsTheLatestSampleAtOrBeforeTheTriggerStamp) {
  SourceAssembler a = twoSources();
  a.add(1, 0.5, v2(1, 2), 0.0);
  a.add(0, 1.0, v1(5), 0.0);
  EXPECT_TRUE(a.poll(0.0).empty());   // source 1 may still deliver a sample stamped in (0.5, 1]
  a.add(1, 1.5, v2(3, 4), 0.01);      // it did not: 0.5's is held at t = 1
  std::vector<AssembledSample> out = a.poll(0.01);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].value, (Vector(3) << 5, 1, 2).finished());
  a.add(0, 2.0, v1(6), 0.02);         // 1.5's now, after the wait times out
  EXPECT_TRUE(a.poll(0.069).empty());
  EXPECT_DOUBLE_EQ(a.nextDeadline().value_or(-1.0), 0.07);
  out = a.poll(0.07);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].status, AssembledStatus::kTimedOut);
  EXPECT_EQ(out[0].value, (Vector(3) << 6, 3, 4).finished());
  EXPECT_FALSE(a.nextDeadline().has_value());
}

TEST(SourceAssembly, NoSampleAtOrBeforeTheStampIsMissing) {
  SourceAssembler a = twoSources();
  a.add(1, 3.0, v2(1, 2), 0.0);
  a.add(0, 2.5, v1(5), 0.0);  // ready (source 1 is past 2.5) but it has nothing ≤ 2.5
  const std::vector<AssembledSample> out = a.poll(0.0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].status, AssembledStatus::kMissing);
  EXPECT_EQ(out[0].missing_source, 1);
  EXPECT_TRUE(std::isnan(out[0].value(1)));
  EXPECT_EQ(out[0].value(0), 5.0);
}

TEST(SourceAssembly, ANonWaitingSourceIsHeldAtOnceAndTriggerNeedNotBeFirst) {
  SourceAssembler a({{2, false}, {1, true}}, AssemblyRule::kTrigger, 1);
  a.add(0, 0.1, v2(1, 2), 0.0);
  a.add(1, 1.0, v1(7), 0.0);
  const std::vector<AssembledSample> out = a.poll(0.0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].status, AssembledStatus::kComplete);
  EXPECT_EQ(out[0].value, (Vector(3) << 1, 2, 7).finished());
}

TEST(SourceAssembly, WaitingSamplesAreBoundedAndGoOutInStampOrder) {
  SourceAssembler a = twoSources(10.0, 3);
  a.add(1, 0.0, v2(0, 0), 0.0);
  for (int k = 1; k <= 5; ++k) a.add(0, k, v1(k), 0.0);
  std::vector<AssembledSample> out = a.poll(0.0);
  ASSERT_EQ(out.size(), 2u);  // 5 waiting, at most 3 kept: the two oldest went out
  EXPECT_EQ(out[0].t, 1.0);
  EXPECT_EQ(out[1].t, 2.0);
  EXPECT_EQ(out[1].status, AssembledStatus::kTimedOut);
  a.add(1, 4.0, v2(4, 4), 0.0);  // releases 3 and 4, 5 still waits
  out = a.poll(0.0);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].value, (Vector(3) << 3, 0, 0).finished());
  EXPECT_EQ(out[1].value, (Vector(3) << 4, 4, 4).finished());
  EXPECT_EQ(out[1].status, AssembledStatus::kComplete);
}

TEST(SourceAssembly, ASourceGoingBackRestartsItsHistory) {
  SourceAssembler a = twoSources();
  a.add(1, 9.0, v2(9, 9), 0.0);
  a.add(1, 1.0, v2(1, 1), 0.0);  // a looping bag: 9.0 belongs to the old pass
  a.add(0, 1.0, v1(1), 0.0);
  std::vector<AssembledSample> out = a.poll(0.0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].value, (Vector(3) << 1, 1, 1).finished());
}

TEST(SourceAssembly, UpdateRuleSendsTheWholeVectorAtEachSourcesStamp) {
  SourceAssembler a({{1, true}, {2, true}}, AssemblyRule::kUpdate);
  a.add(0, 1.0, v1(1), 0.0);
  EXPECT_TRUE(a.poll(0.0).empty());  // source 1 has not delivered yet
  a.add(1, 1.5, v2(2, 3), 0.0);
  a.add(0, 2.0, v1(4), 0.0);
  const std::vector<AssembledSample> out = a.poll(0.0);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].t, 1.5);
  EXPECT_EQ(out[0].value, (Vector(3) << 1, 2, 3).finished());
  EXPECT_EQ(out[1].t, 2.0);
  EXPECT_EQ(out[1].value, (Vector(3) << 4, 2, 3).finished());
}

TEST(SourceAssembly, BadArgumentsAreErrorsAndBadSamplesIgnored) {
  EXPECT_THROW(SourceAssembler({}, AssemblyRule::kTrigger), Error);
  EXPECT_THROW(SourceAssembler({{0, true}}, AssemblyRule::kTrigger), Error);
  EXPECT_THROW(SourceAssembler({{1, true}}, AssemblyRule::kTrigger, 1), Error);
  EXPECT_THROW(SourceAssembler({{1, true}}, AssemblyRule::kTrigger, 0, -1.0), Error);
  SourceAssembler a = twoSources();
  a.add(0, 1.0, v2(1, 2), 0.0);                 // wrong width
  a.add(2, 1.0, v1(1), 0.0);                    // no such source
  a.add(0, std::nan(""), v1(1), 0.0);           // no stamp
  EXPECT_TRUE(a.poll(1.0).empty());
}

}  // namespace
}  // namespace reset_uio

namespace reset_uio {
namespace {

TEST(SourceAssembly, FlushSendsOutEveryWaitingSample) {
  SourceAssembler a = twoSources(10.0);
  a.add(1, 0.5, v2(1, 2), 0.0);
  a.add(0, 1.0, v1(5), 0.0);  // waits for source 1's sample at 1.0
  a.add(0, 1.1, v1(6), 0.0);
  EXPECT_TRUE(a.poll(0.1).empty());
  EXPECT_EQ(a.nextDeadline().value_or(-1.0), 10.0);
  a.flush(0.2);  // at shutdown: both go, with the held sample, flagged timed out
  const std::vector<AssembledSample> out = a.poll(0.2);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].t, 1.0);
  EXPECT_EQ(out[1].t, 1.1);
  EXPECT_EQ(out[0].status, AssembledStatus::kTimedOut);
  EXPECT_EQ(out[1].value, (Vector(3) << 6, 1, 2).finished());
  EXPECT_FALSE(a.nextDeadline().has_value());
}

}  // namespace
}  // namespace reset_uio
