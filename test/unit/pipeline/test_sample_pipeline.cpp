// SamplePipeline (sample_pipeline.h): the one path of the node, replay and the sampled
// simulation. On the paper example: u after its y gives the in-order estimate (the u/y
// wait), the followers run on the same samples, ~estimate's sink comes before the
// followers', the u checks, the clock going back and the shutdown flush.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "paper_fixture.h"
#include "reset_uio/core/pipeline/sample_pipeline.h"
#include "reset_uio/core/simulation/sampled_plant.h"

namespace reset_uio {
namespace {

using test::paperObserver;
using test::paperOptions;
using test::paperPlant;

constexpr double kH = 0.01;

struct Stream {
  std::vector<double> t;
  std::vector<Vector> u, y;
};

Stream paperStream(int samples) {
  SampledPlant plant(paperPlant().sys, kH, (Vector(3) << -5, -5, 10).finished());
  Stream s;
  for (int k = 0; k < samples; ++k) {
    const Vector u = Vector::Constant(1, std::sin(2 * M_PI * 0.2 * k * kH));
    s.t.push_back(1.0 + k * kH);
    s.u.push_back(u);
    s.y.push_back(plant.output());
    plant.step(u, Vector::Constant(1, 2.0 * std::sin(M_PI * k * kH)));
  }
  return s;
}

PipelineOptions withFollowers(double sync_timeout) {
  PipelineOptions o;
  o.sync_timeout = sync_timeout;
  o.kalman.mode = KalmanMode::kBoth;
  o.diagnosis = DiagnosisOptions();
  return o;
}

TEST(SamplePipeline, UAfterItsYGivesTheInOrderEstimateAndFollowersRunAfterTheEstimateSink) {
  const Stream s = paperStream(300);
  SamplePipeline in_order(paperObserver(), paperOptions(), withFollowers(0.0));
  SamplePipeline late_u(paperObserver(), paperOptions(), withFollowers(10.0));
  std::vector<Vector> x_in_order, x_late, kf_in_order, kf_late;
  std::vector<char> order;
  in_order.setSinks(nullptr, [&](const ProcessedSample&) {
    x_in_order.push_back(in_order.estimator().estimate());
    kf_in_order.push_back(in_order.kalman().augmented()->estimate());
  });
  late_u.setSinks([&](const ProcessedSample& p) {
                    order.push_back('e');
                    EXPECT_FALSE(p.release.late());
                  },
                  [&](const ProcessedSample&) {
                    order.push_back('f');
                    x_late.push_back(late_u.estimator().estimate());
                    kf_late.push_back(late_u.kalman().augmented()->estimate());
                  });
  for (size_t k = 0; k < s.t.size(); ++k) {
    EXPECT_FALSE(in_order.pushU(s.t[k], s.u[k], 0.0));
    in_order.pushY(s.t[k], s.y[k], 0.0);
    late_u.pushY(s.t[k], s.y[k], 0.0);  // y first: it waits for the u at its t_{k-1}
    EXPECT_LE(late_u.held(), 1u);
    EXPECT_FALSE(late_u.pushU(s.t[k], s.u[k], 0.0));
  }
  EXPECT_EQ(late_u.flush(0.0), 0);
  ASSERT_EQ(x_late.size(), s.t.size());
  ASSERT_EQ(x_in_order.size(), s.t.size());
  for (size_t k = 0; k < s.t.size(); ++k) {
    EXPECT_EQ(x_late[k], x_in_order[k]) << k;  // the very same arithmetic: bit for bit
    EXPECT_EQ(kf_late[k], kf_in_order[k]) << k;
  }
  for (size_t k = 0; k + 1 < order.size(); k += 2) EXPECT_EQ(std::string(order.begin() + k, order.begin() + k + 2), "ef");
  ASSERT_NE(late_u.diagnosis(), nullptr);
  EXPECT_TRUE(late_u.diagnosis()->hasSample());
}

TEST(SamplePipeline, UChecksClockGoingBackAndShutdownFlush) {
  const Stream s = paperStream(20);
  SamplePipeline p(paperObserver(), paperOptions(), PipelineOptions{5.0, 10.0, {}, std::nullopt});
  EXPECT_EQ(p.diagnosis(), nullptr);
  EXPECT_EQ(p.kalman().augmented(), nullptr);
  EXPECT_EQ(p.checkU(0.0, Vector::Zero(2))->reason, RejectReason::kInputSize);
  EXPECT_EQ(p.checkU(0.0, Vector::Constant(1, NAN))->reason, RejectReason::kInputNonFinite);
  int processed = 0, late = 0;
  p.setSinks(nullptr, [&](const ProcessedSample& x) {
    ++processed;
    late += x.release.late();
  });
  for (int k = 0; k < 10; ++k) {
    EXPECT_FALSE(p.pushU(s.t[k], s.u[k], 0.0));
    p.pushY(s.t[k], s.y[k], 0.0);
  }
  EXPECT_EQ(p.pushU(s.t[9], s.u[9], 0.0)->reason, RejectReason::kInputStampNotIncreasing);
  for (int k = 10; k < 15; ++k) p.pushY(s.t[k], s.y[k], 0.1);  // u stopped: these wait
  EXPECT_EQ(processed, 11);  // the y at t_10 found the u at t_9
  EXPECT_EQ(p.held(), 4u);
  EXPECT_DOUBLE_EQ(p.nextDeadline().value_or(-1.0), 10.1);
  EXPECT_FALSE(p.observeClock(5.0, 0.2, 1e-3));
  EXPECT_FALSE(p.observeClock(5.0005, 0.2, 1e-3));
  EXPECT_EQ(p.observeClock(2.0, 0.3, 1e-3).value_or(-1.0), 5.0005);  // back: flushed, restarted
  EXPECT_EQ(processed, 15);
  EXPECT_EQ(late, 4);
  EXPECT_FALSE(p.estimator().initialized() && p.held() > 0);
  p.pushY(s.t[15], s.y[15], 0.4);  // the new time line starts over
  EXPECT_EQ(processed, 16);
  p.pushY(s.t[16], s.y[16], 0.5);  // no u since the restart: waits
  EXPECT_EQ(p.flush(0.6), 1);      // shutdown: through, late
  EXPECT_EQ(processed, 17);
  EXPECT_EQ(late, 5);
}

}  // namespace
}  // namespace reset_uio
