// The online noise estimate (noise_sigma: auto, noise_estimate.h) on the paper's example:
// the residual covariance R₁ against the observer's own residual and the small-step limit,
// the estimate against the true σ at 100 Hz after the transient, the floor and the steady
// RMS against the run with σ declared, σ = 0, outliers, bad inputs and the loaders.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "paper_fixture.h"
#include "reset_uio/core/io/design_options_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/io/estimator_options_io.h"
#include "reset_uio/core/model/initial_box.h"
#include "reset_uio/core/runtime/noise_estimate.h"
#include "reset_uio/core/runtime/noise_floor.h"
#include "reset_uio/core/observer/reset_observer.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/simulation/sampled_plant.h"
#include "reset_uio/core/simulation/sampled_simulation.h"
#include "reset_uio/core/design/uio_design.h"

namespace reset_uio {
namespace {

using test::expectErrorNaming;
using test::paperOptions;

const Vector kX0 = (Vector(3) << -5, -5, 10).finished();
constexpr double kRate = 100.0;

struct Trace {
  std::vector<double> t, sigma_hat, floor;
  std::vector<bool> valid;
  std::vector<ResetRecord> resets;
  std::vector<Vector> x_hat;
  double transient_l2 = 0.0, steady_ms = 0.0;  // ‖e‖₂² over [0, 10] s (trapezoid), mean ‖e‖² after
  long steady_count = 0;
  double steadyRms() const { return std::sqrt(steady_ms / static_cast<double>(steady_count)); }
  double validFrom() const {  // first t with a valid estimate, +inf if none
    for (size_t k = 0; k < t.size(); ++k)
      if (valid[k]) return t[k];
    return std::numeric_limits<double>::infinity();
  }
};

// The paper plant at `rate` Hz (u = sin t, v = 0.5 sin 2t + 0.2, both held), white noise of
// std σ on both outputs, `outlier` added to y_2 at the samples in `outliers_at` (s).
Trace run(SampledEstimator& est, double sigma, double t_end, unsigned long seed,
          std::vector<double> outliers_at = {}, double outlier = 0.0, double rate = kRate) {
  SampledPlant plant(est.config().plant, 1.0 / rate, kX0, sigma, seed);
  Trace tr;
  Vector u_prev;
  double last_sq = 0.0;
  for (long k = 0; k <= std::lround(t_end * rate); ++k) {
    const double t = k / rate;
    const Vector u = Vector::Constant(1, std::sin(t));
    const Vector v = Vector::Constant(1, 0.5 * std::sin(2.0 * t) + 0.2);
    Vector y = plant.output();
    for (double at : outliers_at)
      if (std::abs(t - at) < 0.5 / rate) y(1) += outlier;
    const EstimatorStep step = est.process(Sample{t, u_prev, y});
    EXPECT_NE(step.status, SampleStatus::kRejected) << step.detail;
    tr.resets.insert(tr.resets.end(), step.resets.begin(), step.resets.end());
    const double sq = (est.estimate() - plant.state()).squaredNorm();
    if (k > 0 && t <= 10.0 + 1e-9) tr.transient_l2 += 0.5 / rate * (last_sq + sq);
    if (t > 10.0 + 1e-9) {
      tr.steady_ms += sq;
      ++tr.steady_count;
    }
    last_sq = sq;
    tr.t.push_back(t);
    tr.sigma_hat.push_back(est.noiseSigmaEstimate());
    tr.valid.push_back(est.noiseSigmaEstimateValid());
    tr.floor.push_back(est.resetFloor());
    tr.x_hat.push_back(est.estimate());
    plant.step(u, v);
    u_prev = u;
  }
  tr.transient_l2 = std::sqrt(tr.transient_l2);
  return tr;
}

EstimatorOptions autoOptions() {
  EstimatorOptions o = paperOptions();
  o.noise_sigma_auto = true;
  return o;
}

// max_i ‖C e^{N t} e_vi(0)‖² over the box corners, by the matrix exponential (Theorem 3's hull).
double outputBoundAt(const ObserverConfig& config, double t) {
  const Matrix Phi = discretize(config.cuio.N, Matrix::Zero(3, 0), t).Phi;
  const EstimatorOptions o = paperOptions();
  const Matrix E0 = initialVertexErrors(o.x_hat0, o.box_lower, o.box_upper);
  return (config.plant.C * Phi * E0).colwise().squaredNorm().maxCoeff();
}

TEST(NoiseEstimate, ResidualCovarianceIsTheObserversResidualAndHasTheSmallStepLimit) {
  const ObserverConfig config = test::paperObserver();
  const Matrix& C = config.plant.C;
  const Matrix direct = Matrix::Identity(2, 2) + C * config.cuio.E;  // I + C E = [0 1; 0 2]
  EXPECT_LT((direct - test::rows({{0, 1}, {0, 2}})).norm(), 1e-12);
  // The C-UIO itself (ResetObserver, y linear between samples) fed pure white noise of
  // std 1 (x = 0, u = 0): the residual's sample covariance against R₁.
  for (double h : {0.01, 0.05}) {
    const Matrix R1 = residualCovariance(config, h);
    ResetObserver cuio(config.cuio, C);
    std::mt19937_64 rng(5);
    std::normal_distribution<double> normal;
    const auto noise = [&] { return Vector((Vector(2) << normal(rng), normal(rng)).finished()); };
    Vector y = noise();
    cuio.initialize(Vector::Zero(3), y);
    Matrix sum = Matrix::Zero(2, 2);
    const long burn_in = std::lround(20.0 / h), count = 200000;
    for (long k = 0; k < burn_in + count; ++k) {
      const Vector y_next = noise();
      cuio.flow(h, Vector::Zero(1), y, y_next);
      y = y_next;
      const Vector r = y - C * cuio.estimate(y);
      if (k >= burn_in) sum += r * r.transpose();
    }
    const Matrix empirical = sum / static_cast<double>(count);
    // 2e5 samples of a (nearly) one-dof χ²: the trace to ~0.3 % (1σ), asserted at 1.5 %.
    EXPECT_NEAR(empirical.trace() / R1.trace(), 1.0, 0.015) << "h = " << h;
    EXPECT_LT((empirical - R1).norm(), 0.02 * R1.norm()) << "h = " << h << "\n" << empirical << "\n" << R1;
    EXPECT_LT(R1.trace(), direct.squaredNorm());  // the -C Γ₁ term outweighs C Ξ₁ Cᵀ here
  }
  // h → 0: ρ(h) = trace((I+CE)(I+CE)ᵀ) + h [trace(C Σ₁ Cᵀ) - trace((I+CE)(C L)ᵀ)] + O(h²), with
  // Σ₁ the continuous Lyapunov solution of noise_floor.h (Γ₁ ≈ h L / 2, Ξ₁ ≈ h Σ₁).
  const Matrix Sigma1 = stationaryErrorCovariance(config.cuio.N, config.cuio.L, 1.0);
  const double slope =
      (C * Sigma1 * C.transpose()).trace() - (direct * (C * config.cuio.L).transpose()).trace();
  for (double h : {1e-3, 1e-4}) {
    const double measured = (residualCovariance(config, h).trace() - direct.squaredNorm()) / h;
    EXPECT_NEAR(measured, slope, 0.02 * std::abs(slope) + 50.0 * h) << "h = " << h;
  }
}

TEST(NoiseEstimate, TracksTheTrueSigmaAfterTheTransientAndTheFloorFollows) {
  const ObserverConfig config = test::paperObserver();
  const double rho = residualCovariance(config, 1.0 / kRate).trace();
  for (double sigma : {0.01, 0.05, 0.2}) {
    SCOPED_TRACE("sigma " + std::to_string(sigma));
    SampledEstimator est(config, autoOptions());
    const Trace tr = run(est, sigma, 60.0, 11);
    EstimatorOptions declared_options = paperOptions();
    declared_options.noise_sigma = sigma;
    SampledEstimator declared(config, declared_options);
    const Trace exact = run(declared, sigma, 60.0, 11);

    // Not before the vertex bound is below δ × the residual's noise level (with a factor 2 of slack for
    // the gate's short-window level): the transient is over by construction.
    double t_gate = 0.0;
    while (outputBoundAt(config, t_gate) > kNoiseGateDelta * 2.0 * rho * sigma * sigma) t_gate += 0.01;
    const double t_valid = tr.validFrom();
    EXPECT_GE(t_valid, t_gate + (kNoiseMinSamples - 1) / kRate);
    EXPECT_LE(t_valid, 12.0);  // measured 6.2-9.9 s (this seed and seeds 1-3 of doc/noise.md)
    for (size_t k = 0; k < tr.t.size(); ++k) {
      ASSERT_TRUE(std::isfinite(tr.sigma_hat[k]));
      if (!tr.valid[k]) {  // "not yet": no estimate, no floor
        EXPECT_EQ(tr.sigma_hat[k], 0.0);
        EXPECT_EQ(tr.floor[k], 0.0);
      }
      if (tr.t[k] >= 15.0) {
        EXPECT_NEAR(tr.sigma_hat[k] / sigma, 1.0, 0.10) << "t = " << tr.t[k];
      }
    }
    // In steady state the relative std is ≈ √(h / 4 T_w) = 0.9 %; measured within 1 % at the
    // end and 4.4 % after 15 s.
    EXPECT_NEAR(est.noiseSigmaEstimate() / sigma, 1.0, 0.04);
    // The floor is κ trace(P Σ) at σ̂ of the sample it was resolved at, at most once a second.
    double last_change = -1.0;
    for (size_t k = 1; k < tr.t.size(); ++k)
      if (tr.floor[k] != tr.floor[k - 1]) {
        EXPECT_NEAR(tr.floor[k], autoResetFloor(config, tr.sigma_hat[k], 1.0), 1e-12 * tr.floor[k]);
        if (last_change >= 0.0) {
          EXPECT_GE(tr.t[k] - last_change, kNoiseFloorUpdatePeriod - 1e-9);
        }
        last_change = tr.t[k];
      }
    EXPECT_GT(last_change, 50.0);  // it keeps following
    // What it does: the steady RMS (t > 10 s) as with σ declared exactly (measured ≤ 0.02 %
    // above), the transient's ‖e‖₂ too (≤ 0.05 %); 1-2 more resets (before the floor exists).
    EXPECT_NEAR(tr.steadyRms() / exact.steadyRms(), 1.0, 0.02);
    EXPECT_NEAR(tr.transient_l2 / exact.transient_l2, 1.0, 0.005);
    EXPECT_GE(tr.resets.size(), exact.resets.size());
    EXPECT_LE(tr.resets.size(), exact.resets.size() + 4);
  }
}

TEST(NoiseEstimate, WithoutNoiseTheEstimateIsNearZeroAndTheTransientUnchanged) {
  const ObserverConfig config = test::paperObserver();
  SampledEstimator est(config, autoOptions());
  SampledEstimator plain(config, paperOptions());
  const Trace tr = run(est, 0.0, 60.0, 1), paper = run(plain, 0.0, 60.0, 1);
  const double t_valid = tr.validFrom();
  // The residual without noise is the intersample error of the linear-y flow only: σ̂ is
  // 4e-6 (measured), far below any real σ, and the floor ~1e-10 (V of the vertices ≥ 1e-9
  // for the transient's resets).
  EXPECT_GT(t_valid, 10.0);   // measured 17.7 s: the transient window is the paper rule's
  EXPECT_LT(est.noiseSigmaEstimate(), 1e-5);
  EXPECT_LT(est.resetFloor(), 1e-9);
  for (size_t k = 0; k < tr.t.size() && tr.t[k] < t_valid; ++k)
    ASSERT_EQ(tr.x_hat[k], paper.x_hat[k]) << "t = " << tr.t[k];  // bit-identical until then
  EXPECT_EQ(tr.transient_l2, paper.transient_l2);
  size_t before = 0;
  while (before < paper.resets.size() && paper.resets[before].t < t_valid) ++before;
  ASSERT_GE(before, 5u);
  for (size_t k = 0; k < before; ++k) EXPECT_EQ(tr.resets[k].t, paper.resets[k].t);
  EXPECT_LT(tr.steadyRms(), 1.02 * paper.steadyRms());  // measured 0.979×: fewer resets, same error
  // Auto off (the default) is the paper's rule: no estimate object, floor 0.
  EXPECT_EQ(plain.noiseEstimator(), nullptr);
  EXPECT_EQ(plain.resetFloor(), 0.0);
}

TEST(NoiseEstimate, OutliersAreDroppedWithTheirTailAndARestartKeepsTheEstimate) {
  const ObserverConfig config = test::paperObserver();
  const double sigma = 0.05;
  SampledEstimator clean_est(config, autoOptions()), est(config, autoOptions());
  const Trace clean = run(clean_est, sigma, 60.0, 4);
  const Trace dirty = run(est, sigma, 60.0, 4, {20.0, 35.0, 50.0}, 1000.0 * sigma);
  ASSERT_NE(est.noiseEstimator(), nullptr);
  EXPECT_GE(est.noiseEstimator()->outliers(), 3);
  EXPECT_NEAR(est.noiseSigmaEstimate() / clean_est.noiseSigmaEstimate(), 1.0, 0.03);  // measured 0.3 %
  // Unguarded, the outliers and their tails would ruin it: the plain EWMA of ‖r‖²/ρ over the
  // same samples peaks at 25 σ (measured).
  const double rho = residualCovariance(config, 1.0 / kRate).trace();
  SampledPlant plant(config.plant, 1.0 / kRate, kX0, sigma, 4);
  SampledEstimator naive(config, paperOptions());
  double v = sigma * sigma, peak = 0.0;
  Vector u_prev;
  for (long k = 0; k <= 6000; ++k) {
    const double t = k / kRate;
    Vector y = plant.output();
    if (k == 2000 || k == 3500 || k == 5000) y(1) += 1000.0 * sigma;
    naive.process(Sample{t, u_prev, y});
    if (t > 15.0) {
      v += (1.0 - std::exp(-1.0 / (kRate * kDefaultNoiseSigmaWindow))) *
           ((y - config.plant.C * naive.baselineEstimate()).squaredNorm() / rho - v);
      peak = std::max(peak, v);
    }
    u_prev = Vector::Constant(1, std::sin(t));
    plant.step(u_prev, Vector::Constant(1, 0.5 * std::sin(2.0 * t) + 0.2));
  }
  EXPECT_GT(std::sqrt(peak) / sigma, 10.0);
  for (size_t k = 0; k < dirty.t.size(); ++k)
    if (dirty.t[k] > 15.0) {
      EXPECT_NEAR(dirty.sigma_hat[k] / sigma, 1.0, 0.10) << "t = " << dirty.t[k];
    }

  // A gap restarts the observer: the estimate stays, the gate closes with the new transient.
  SampledPlant plant2(config.plant, 0.01, kX0, sigma, 9);
  SampledEstimator gap(config, autoOptions());
  for (long k = 0; k <= 2500; ++k) {
    gap.process(Sample{k / 100.0, Vector::Constant(1, 0.0), plant2.output()});
    plant2.step(Vector::Constant(1, 0.0), Vector::Constant(1, 0.2));
  }
  ASSERT_TRUE(gap.noiseSigmaEstimateValid());
  const double before = gap.noiseSigmaEstimate();
  EXPECT_EQ(gap.process(Sample{30.0, Vector::Constant(1, 0.0), plant2.output()}).reason, RejectReason::kGap);
  gap.process(Sample{30.01, Vector::Constant(1, 0.0), plant2.output()});
  EXPECT_FALSE(gap.noiseEstimator()->transientOver());
  EXPECT_EQ(gap.noiseSigmaEstimate(), before);
  EXPECT_NEAR(gap.resetFloor(), autoResetFloor(config, before, 1.0), 1e-9 * gap.resetFloor());
}

// A burst, not a single spike: y + 1e6 for 0.5 s (below max_abs_value). Before, the gate's level S
// followed the burst (16× per sample), the hold-off ran out inside the C-UIO's long tail, and σ̂
// went 0.05 -> 20 (401 at 60 s; 0.11 -> 955 in the red-team run). The outlier level is now the
// median of s over T_w and every outlier re-arms the hold: σ̂ stays within 10 % throughout
// (measured 2.3 %). A real rise of σ (×4, persistent) is no burst: σ̂ follows it once it fills
// half the window (outliers till then), then at the EWMA's pace (T_w = 30 s): measured 12.8 %
// low 70 s after the rise, within 10 % from 90 s after it.
TEST(NoiseEstimate, ABurstOfOutliersIsHeldAndARealRiseOfSigmaIsFollowed) {
  const ObserverConfig config = test::paperObserver();
  SampledEstimator est(config, autoOptions());
  const double sigma = 0.05;
  SampledPlant plant(config.plant, 0.01, kX0, sigma, 5);
  std::mt19937 extra_noise(17);
  std::normal_distribution<double> normal(0.0, std::sqrt(0.2 * 0.2 - sigma * sigma));  // σ → 0.2 at 70 s
  Vector u_prev;
  double worst_burst = 0.0, worst_rise_late = 0.0;
  for (long k = 0; k <= 17000; ++k) {
    const double t = k / 100.0;
    Vector y = plant.output();
    if (t >= 20.0 && t < 20.5) y.array() += 1e6;
    if (t >= 70.0) y += Vector::NullaryExpr(2, [&] { return normal(extra_noise); });
    ASSERT_NE(est.process(Sample{t, u_prev, y}).status, SampleStatus::kRejected);
    if (t >= 15.0 && t < 70.0) worst_burst = std::max(worst_burst, std::abs(est.noiseSigmaEstimate() / sigma - 1.0));
    if (t >= 160.0) worst_rise_late = std::max(worst_rise_late, std::abs(est.noiseSigmaEstimate() / 0.2 - 1.0));
    u_prev = Vector::Constant(1, std::sin(t));
    plant.step(u_prev, Vector::Constant(1, 0.5 * std::sin(2.0 * t) + 0.2));
  }
  EXPECT_LT(worst_burst, 0.10);  // measured 0.023
  EXPECT_GT(est.noiseEstimator()->outliers(), 50);  // the burst and its tail, held
  EXPECT_LT(worst_rise_late, 0.10);
  RecordProperty("worst_burst", std::to_string(worst_burst));
  RecordProperty("worst_rise_late", std::to_string(worst_rise_late));
  std::printf("burst: worst |sigma_hat/sigma - 1| %.4f; rise: from 90 s after it %.4f\n", worst_burst, worst_rise_late);
}

// x_hat0: from_output with auto: σ unknown is no σ = 0 (the face through y(0) would miss x(0)
// under noise), so the first start takes the whole box (its 8 corners, x̂(0) = (y_1, 0, y_2)
// from y(0)); once σ̂ is valid a restart cuts the box by |C x - y| <= slab_k σ̂.
TEST(NoiseEstimate, FromOutputStartsFromTheWholeBoxUntilSigmaIsEstimatedThenFromItsSlab) {
  const ObserverConfig config = test::paperObserver();
  EstimatorOptions o = autoOptions();
  o.x_hat0_mode = InitialEstimate::kFromOutput;
  o.box_lower = Vector::Constant(3, -20.0);
  o.box_upper = Vector::Constant(3, 20.0);
  SampledEstimator est(config, o);
  const Vector y0 = (Vector(2) << -5.01, 10.02).finished();
  const EstimatorStep first = est.process(Sample{0.0, Vector(), y0});
  ASSERT_EQ(first.status, SampleStatus::kInitialized);
  EXPECT_NE(first.detail.find("sigma not estimated yet"), std::string::npos) << first.detail;
  EXPECT_EQ(est.initialSet().vertices.cols(), 8);
  EXPECT_LT((est.initialSet().x_hat0 - (Vector(3) << -5.01, 0.0, 10.02).finished()).norm(), 1e-12);
  EXPECT_LT((est.estimate() - est.initialSet().x_hat0).norm(), 1e-12);  // x̂ = Z - E y = x̂(0)
  // The same with σ declared 0: the face through y(0), a segment along x_2.
  EstimatorOptions zero = o;
  zero.noise_sigma_auto = false;
  SampledEstimator face(config, zero);
  face.process(Sample{0.0, Vector(), y0});
  EXPECT_EQ(face.initialSet().vertices.cols(), 2);

  est.reinitialize();
  run(est, 0.05, 20.0, 5);
  ASSERT_TRUE(est.noiseSigmaEstimateValid());
  const double sigma_hat = est.noiseSigmaEstimate();
  est.reinitialize();
  const Vector y1 = (Vector(2) << -4.9, 9.95).finished();
  const EstimatorStep restart = est.process(Sample{100.0, Vector(), y1});
  ASSERT_EQ(restart.status, SampleStatus::kInitialized);
  EXPECT_EQ(restart.detail.find("sigma not estimated"), std::string::npos) << restart.detail;
  const Matrix& V = est.initialSet().vertices;
  ASSERT_EQ(V.cols(), 8);  // the prism y ± 3 σ̂ in x_1, x_3, the box in x_2
  const double delta = kDefaultSlabK * sigma_hat;
  EXPECT_NEAR(V.row(0).minCoeff(), y1(0) - delta, 1e-9);
  EXPECT_NEAR(V.row(0).maxCoeff(), y1(0) + delta, 1e-9);
  EXPECT_NEAR(V.row(2).minCoeff(), y1(1) - delta, 1e-9);
  EXPECT_NEAR(V.row(2).maxCoeff(), y1(1) + delta, 1e-9);
  EXPECT_EQ(V.row(1).minCoeff(), -20.0);
  EXPECT_EQ(V.row(1).maxCoeff(), 20.0);
}

// A plant whose unknown input reaches its only output: rank CD = p, I + C E = 0.
ObserverConfig everyOutputSeesTheUnknownInput() {
  ObserverConfig c;
  c.plant.A = test::rows({{0, 1}, {-1, -1}});
  c.plant.B = test::rows({{0}, {1}});
  c.plant.C = test::rows({{1, 0}});
  c.plant.D = test::rows({{1}, {0}});
  c.cuio = designCuio(c.plant, Matrix::Ones(2, 1), GainSpec{});
  return c;
}

TEST(NoiseEstimate, BadInputsAreNamedErrorsAndSamplesNeverThrow) {
  const ObserverConfig config = test::paperObserver();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double window : {0.0, -1.0, nan, std::numeric_limits<double>::infinity()}) {
    for (bool on : {true, false}) {
      EstimatorOptions o = paperOptions();
      o.noise_sigma_auto = on;
      o.noise_sigma_window = window;
      expectErrorNaming("noise_sigma_window", [&] { SampledEstimator est(config, o); });
    }
    expectErrorNaming("noise_sigma_window", [&] { NoiseEstimator estimator(config, window); });
  }
  const ObserverConfig blind = everyOutputSeesTheUnknownInput();
  ASSERT_LT((Matrix::Identity(1, 1) + blind.plant.C * blind.cuio.E).norm(), 1e-12);
  expectErrorNaming("noise_sigma", [&] { NoiseEstimator estimator(blind); });
  expectErrorNaming("noise_sigma", [&] { residualCovariance(blind, 0.01); });
  expectErrorNaming("dt", [&] { residualCovariance(config, 0.0); });
  expectErrorNaming("dt", [&] { residualCovariance(config, nan); });

  // Samples: a bad dt, residual or vertex set, or none before restart(), is skipped, never a throw/NaN.
  NoiseEstimator noise(config);
  const Matrix E0 = initialVertexErrors(Vector::Zero(3), paperOptions().box_lower, paperOptions().box_upper);
  EXPECT_FALSE(noise.add(0.01, Vector::Zero(2), E0));  // no restart() yet
  noise.restart(E0);
  EXPECT_FALSE(noise.add(nan, Vector::Zero(2), E0));
  EXPECT_FALSE(noise.add(-0.01, Vector::Zero(2), E0));
  EXPECT_FALSE(noise.add(0.01, Vector::Constant(2, nan), E0));
  EXPECT_FALSE(noise.add(0.01, Vector::Zero(3), E0));
  EXPECT_FALSE(noise.add(0.01, Vector::Zero(2), Matrix::Zero(2, 2)));  // vertices of the wrong size
  EXPECT_FALSE(noise.add(0.01, Vector::Zero(2), Matrix::Constant(3, 2, nan)));
  EXPECT_EQ(noise.sigma(), 0.0);
  EXPECT_FALSE(noise.valid());

  // The estimator with auto: NaN y rejected as ever; toggling auto on and off mid-run.
  EstimatorOptions o = paperOptions();
  o.noise_sigma = 0.05;
  SampledEstimator est(config, o);
  const double declared_floor = est.resetFloor();
  SampledPlant plant(config.plant, 0.01, kX0, 0.05, 2);
  for (long k = 0; k <= 2000; ++k) {
    if (k == 100) {
      est.setNoiseSigmaAuto(true);
      EXPECT_EQ(est.resetFloor(), 0.0);  // a fresh estimate: no floor yet
    }
    Vector y = plant.output();
    if (k % 500 == 7) y(0) = nan;
    EstimatorStep step;
    EXPECT_NO_THROW(step = est.process(Sample{k / 100.0, Vector::Constant(1, 0.0), y}));
    if (k % 500 == 7) {
      EXPECT_EQ(step.reason, RejectReason::kOutputNonFinite);
    }
    EXPECT_TRUE(est.estimate().allFinite());
    plant.step(Vector::Constant(1, 0.0), Vector::Constant(1, 0.2));
  }
  ASSERT_TRUE(est.noiseSigmaEstimateValid());  // started mid-run from e^{N t} e_vi(0)
  EXPECT_NEAR(est.noiseSigmaEstimate() / 0.05, 1.0, 0.10);
  EXPECT_EQ(est.noiseSigmaInUse(), est.noiseSigmaEstimate());
  est.setNoiseOptions(0.05, 0.3, 1.0);  // a number overrides auto: the estimate goes on, not the floor
  for (long k = 2001; k <= 2300; ++k) {
    est.process(Sample{k / 100.0, Vector::Constant(1, 0.0), plant.output()});
    plant.step(Vector::Constant(1, 0.0), Vector::Constant(1, 0.2));
  }
  EXPECT_EQ(est.resetFloor(), 0.3);
  EXPECT_TRUE(est.noiseSigmaEstimateValid());
  est.setNoiseOptions(0.05, std::nullopt, 1.0);
  EXPECT_NEAR(est.resetFloor(), autoResetFloor(config, est.noiseSigmaEstimate(), 1.0), 1e-12);
  est.setNoiseSigmaAuto(false);
  EXPECT_EQ(est.noiseEstimator(), nullptr);
  EXPECT_EQ(est.resetFloor(), declared_floor);  // back to the declared σ
  EXPECT_EQ(est.noiseSigmaInUse(), 0.05);
}

TEST(NoiseEstimate, LoadersTakeAutoWhereItMeansSomethingAndRefuseItElsewhere) {
  const std::string box = "initial_state_box: {lower: [-5, -5, 10], upper: [-5, 5, 10]}";
  const auto parse = [&](const std::string& extra) {
    return parseEstimatorOptions(YAML::Load("{" + box + ", " + extra + "}"), 3, "~");
  };
  const EstimatorOptions a = parse("noise_sigma: auto");
  EXPECT_TRUE(a.noise_sigma_auto);
  EXPECT_EQ(a.noise_sigma, 0.0);
  EXPECT_EQ(a.noise_sigma_window, kDefaultNoiseSigmaWindow);
  EXPECT_FALSE(parse("noise_sigma: 0.05").noise_sigma_auto);
  const EstimatorOptions b = parse("noise_sigma: 0.05, noise_sigma_auto: true, noise_sigma_window: 12");
  EXPECT_TRUE(b.noise_sigma_auto);  // the reconfigure switch wins, as reset_floor_auto does
  EXPECT_EQ(b.noise_sigma, 0.05);
  EXPECT_EQ(b.noise_sigma_window, 12.0);
  EXPECT_FALSE(parseEstimatorOptions(YAML::Load("{" + box + "}"), 3, "~").noise_sigma_auto);
  expectErrorNaming("~noise_sigma", [&] { parse("noise_sigma: auto, noise_sigma_auto: false"); });
  expectErrorNaming("noise_sigma", [&] { parse("noise_sigma: automatic"); });
  expectErrorNaming("noise_sigma_auto", [&] { parse("noise_sigma_auto: maybe"); });
  expectErrorNaming("noise_sigma_window", [&] { parse("noise_sigma: auto, noise_sigma_window: 0"); });
  expectErrorNaming("noise_sigma_window", [&] { parse("noise_sigma_window: .nan"); });
  // The plant/observer YAML's noise_sigma is the simulated noise: auto is refused, clearly.
  try {
    parseSamplingKeys(YAML::Load("{sample_rate: 100, noise_sigma: auto}"));
    ADD_FAILURE() << "auto accepted as the simulated noise";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("noise_sigma"), std::string::npos) << err.what();
    const std::string what = err.what();
    EXPECT_NE(what.find("replay --noise-sigma=auto"), std::string::npos) << what;
  }
  expectErrorNaming("notes/noise_sigma",
                    [&] { parseSamplingKeys(YAML::Load("{notes: {noise_sigma: auto}}")); });

  // The CLI: replay takes --noise-sigma=auto; simulate refuses it (its noise is the truth).
  const ObserverConfig config = test::paperObserver();
  const test::TempDir tmp;
  const std::string dir = tmp.path(), samples = tmp.file("samples.csv"), csv = tmp.file("out.csv");
  test::writeNoisySamples(samples, config, 0.05, 3);
  const std::string observer = test::sourcePath("config/paper_example_observer.yaml");
  const std::string common = "replay " + observer + " --samples=" + samples +
                             " --box-lower=-5,-5,10 --box-upper=-5,5,10 --json --noise-sigma=auto";
  const test::ToolRun replay = test::runDesignTool(common + " --csv=" + csv, dir);
  const test::ToolRun bad_window = test::runDesignTool(common + " --noise-sigma-window=0", dir);
  const test::ToolRun simulate = test::runDesignTool(
      "simulate " + observer + " --x0=-5,-5,10 --box-lower=-5,-5,10 --box-upper=-5,5,10"
      " --sample-rate=100 --noise-sigma=auto --t-end=1", dir);
  std::ifstream csv_in(csv);
  std::string header;
  std::getline(csv_in, header);
  ASSERT_EQ(replay.code, 0) << replay.err;
  const auto j = nlohmann::json::parse(replay.out);
  EXPECT_TRUE(j["noise_sigma_auto"].get<bool>());
  EXPECT_TRUE(j["noise_sigma_estimate_valid"].get<bool>());
  const double estimate = j["noise_sigma_estimate"].get<double>();
  EXPECT_NEAR(estimate / 0.05, 1.0, 0.10);
  EXPECT_LT(j["noise_sigma_valid_at"].get<double>(), 12.0);
  EXPECT_NEAR(j["reset_floor"].get<double>(), autoResetFloor(config, estimate, 1.0),
              0.05 * j["reset_floor"].get<double>());  // re-resolved within the last second
  EXPECT_NE(header.find(",noise_sigma_estimate,reset_floor"), std::string::npos) << header;
  EXPECT_NE(bad_window.code, 0);
  EXPECT_NE(bad_window.err.find("noise_sigma_window"), std::string::npos) << bad_window.err;
  EXPECT_EQ(simulate.code, 2) << simulate.err;
  EXPECT_NE(simulate.err.find("--noise-sigma=auto is replay's"), std::string::npos) << simulate.err;
}

}  // namespace
}  // namespace reset_uio
