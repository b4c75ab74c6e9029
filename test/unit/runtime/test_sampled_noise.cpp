// The sampled C-UIO's one noise model (sampled_noise.h): R₁ and Σ₁ from the same Φ, Γ₁, Ξ₁
// against their definitions, and the one period cache (when a model is due, gaps, bad dt).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "paper_fixture.h"
#include "core/numerics/lyapunov.h"
#include "reset_uio/core/runtime/sampled_noise.h"

namespace reset_uio {
namespace {

TEST(SampledNoise, BothCovariancesComeFromOneModel) {
  const ObserverConfig config = test::paperObserver();
  const double h = 0.01;
  const SampledNoiseModel model(config, h);
  const DiscreteStep step = discretize(config.cuio.N, config.cuio.L, h);
  EXPECT_EQ(model.step.Gamma1, step.Gamma1);
  // Ξ₁ solves the Stein equation Φ Ξ Φᵀ - Ξ + B_ξ B_ξᵀ = 0.
  const Matrix B_xi = step.Phi * step.Gamma1 + step.Gamma0 - step.Gamma1;
  const Matrix stein = step.Phi * model.Xi * step.Phi.transpose() - model.Xi + B_xi * B_xi.transpose();
  EXPECT_LT(stein.norm(), 1e-12 * std::max(1.0, model.Xi.norm()));
  const Matrix& C = config.plant.C;
  const long p = C.rows();
  const Matrix D_r = Matrix::Identity(p, p) + C * config.cuio.E - C * step.Gamma1;
  EXPECT_LT((residualCovariance(config, h) - (D_r * D_r.transpose() + C * model.Xi * C.transpose())).norm(), 1e-14);
  const Matrix G = step.Gamma1 - config.cuio.E;
  EXPECT_LT((estimateNoiseCovariance(config, h) - (model.Xi + G * G.transpose())).norm(), 1e-14);
  test::expectErrorNaming("dt", [&] { SampledNoiseModel(config, 0.0); });
  test::expectErrorNaming("dt", [&] { residualCovariance(config, std::numeric_limits<double>::quiet_NaN()); });
}

TEST(SamplePeriodCache, IsDueUntilTakenAndAgainAfterAFivePercentMove) {
  SamplePeriodCache period;
  EXPECT_FALSE(period.due());  // no period yet
  EXPECT_FALSE(period.hasModel());
  period.add(0.01);
  EXPECT_EQ(period.mean(), 0.01);  // the first period exactly
  EXPECT_TRUE(period.due());
  period.taken();
  EXPECT_TRUE(period.hasModel());
  EXPECT_FALSE(period.due());
  for (int k = 0; k < 1000; ++k) period.add(0.0104);  // h̄ → 0.0104: 4 % off
  EXPECT_NEAR(period.mean(), 0.0104, 1e-6);
  EXPECT_FALSE(period.due());
  for (int k = 0; k < 2000; ++k) period.add(0.0106);  // 6 %
  EXPECT_TRUE(period.due());
  period.taken();
  EXPECT_FALSE(period.due());
}

TEST(SamplePeriodCache, IgnoresBadPeriodsAndGaps) {
  SamplePeriodCache period(1.0);
  period.add(0.0);
  period.add(-0.1);
  period.add(std::numeric_limits<double>::quiet_NaN());
  period.add(std::numeric_limits<double>::infinity());
  period.add(5.0);  // a gap: no period
  EXPECT_EQ(period.mean(), 0.0);
  period.add(0.02);
  EXPECT_EQ(period.mean(), 0.02);
  period.add(5.0);
  EXPECT_EQ(period.mean(), 0.02);
  SamplePeriodCache open;  // no gap limit: a long period is averaged in
  open.add(0.02);
  open.add(5.0);
  EXPECT_GT(open.mean(), 0.02);
}

}  // namespace
}  // namespace reset_uio
