// The Kalman baselines (augmented_kalman.h, gillijns_de_moor.h, kalman_baselines.h):
// one predict/update of a scalar plant by hand, the augmented filter's steady covariance
// against the DARE (SLICOT SB02OD), the Gillijns-De Moor filter exact on noise-free samples
// (d̂ = v's held value) and equal to the Kalman filter whose d is white of huge variance,
// both below the C-UIO's steady RMS under noise, the rank condition, bad samples.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "paper_fixture.h"
#include "reset_uio/core/numerics/discretization.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/baselines/kalman_baselines.h"
#include "core/numerics/riccati.h"
#include "reset_uio/core/simulation/sampled_plant.h"
#include "reset_uio/core/simulation/sampled_simulation.h"

namespace reset_uio {
namespace {

using test::expectErrorNaming;
using test::rows;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Vector vec(std::initializer_list<double> v) {
  Vector out(static_cast<long>(v.size()));
  long i = 0;
  for (double e : v) out(i++) = e;
  return out;
}

// x' = a x + b u + d v, y = c x.
LinearSystem scalarPlant(double a, double b, double c, double d) {
  return LinearSystem{rows({{a}}), rows({{b}}), rows({{c}}), rows({{d}})};
}

Matrix paperP0() {
  const EstimatorOptions o = test::paperOptions();
  return initialCovariance(o.x_hat0, o.box_lower, o.box_upper);
}

double paperV(double t) { return 0.5 * std::sin(2.0 * t) + 0.2 + (t >= 0.5 ? 1.0 : 0.0); }

TEST(KalmanBaselines, InitialCovarianceIsTheMeanSquareErrorOfXHat0OnTheBox) {
  // Paper box: x1 = -5 and x3 = 10 pinned, x2 ∈ [-5, 5]; x̂(0) = 0.
  const Matrix P0 = paperP0();
  EXPECT_NEAR(P0(0, 0), 25.0, 1e-15);
  EXPECT_NEAR(P0(1, 1), 100.0 / 12.0, 1e-13);
  EXPECT_NEAR(P0(2, 2), 100.0, 1e-13);
  EXPECT_EQ((P0 - Matrix(P0.diagonal().asDiagonal())).norm(), 0.0);
  // x̂(0) at the centre: the uniform's variance (upper - lower)²/12.
  const Matrix Pc = initialCovariance(vec({1.0}), vec({-2.0}), vec({4.0}));
  EXPECT_NEAR(Pc(0, 0), 3.0, 1e-15);
  expectErrorNaming("x_hat0", [] { initialCovariance(vec({0, 0}), vec({-1}), vec({1})); });
  expectErrorNaming("initial_state_box", [] { initialCovariance(vec({0}), vec({1}), vec({-1})); });
}

TEST(AugmentedKalman, ScalarPlantMatchesOnePredictAndUpdateByHand) {
  const double a = -0.7, b = 0.5, c = 2.0, d = 1.3, qv = 0.4, sigma = 0.1, vv0 = 0.8, h = 0.05;
  const double x0 = 0.3, P0 = 0.6, y0 = 1.0, u = 0.2, y1 = 0.9;
  AugmentedKalman kf(scalarPlant(a, b, c, d), {qv, vv0, sigma});
  kf.reset(vec({x0}), rows({{P0}}));
  ASSERT_EQ(kf.step({0.0, Vector(), vec({y0})}).status, SampleStatus::kInitialized);
  // k = 0: the update of the prior [x0; 0], diag(P0, vv0) with y0 (v unseen: unchanged).
  const double r = sigma * sigma, S0 = c * c * P0 + r;
  const double x = x0 + P0 * c / S0 * (y0 - c * x0), Pxx = P0 - P0 * P0 * c * c / S0;
  EXPECT_NEAR(kf.estimate()(0), x, 1e-12);
  EXPECT_NEAR(kf.covariance()(0, 0), Pxx, 1e-12);
  EXPECT_NEAR(kf.augmentedCovariance()(1, 1), vv0, 1e-12);

  ASSERT_EQ(kf.step({h, vec({u}), vec({y1})}).status, SampleStatus::kFlowed);
  // k = 1: Φ_z = [[e, g], [0, 1]], e = e^{ah}, g = d (e - 1)/a, Γ_u = b (e - 1)/a and
  // Q_d = q_v ∫₀ʰ [g(s)², g(s); g(s), 1] ds with g(s) = d (e^{as} - 1)/a.
  const double e = std::exp(a * h), g = d * (e - 1) / a, gu = b * (e - 1) / a;
  const double Q11 = qv * d * d / (a * a) * ((e * e - 1) / (2 * a) - 2 * (e - 1) / a + h);
  const double Q12 = qv * d / a * ((e - 1) / a - h), Q22 = qv * h;
  const AugmentedKalman::Model& md = kf.model(h);
  EXPECT_NEAR(md.Q(0, 0), Q11, 1e-12);
  EXPECT_NEAR(md.Q(0, 1), Q12, 1e-12);
  EXPECT_NEAR(md.Q(1, 1), Q22, 1e-12);
  const double xp = e * x + gu * u, vp = 0.0;
  const double Pp11 = e * e * Pxx + g * g * vv0 + Q11, Pp12 = g * vv0 + Q12, Pp22 = vv0 + Q22;
  const double S = c * c * Pp11 + r, K1 = Pp11 * c / S, K2 = Pp12 * c / S, inn = y1 - c * xp;
  EXPECT_NEAR(kf.estimate()(0), xp + K1 * inn, 1e-12);
  EXPECT_NEAR(kf.unknownInputEstimate()(0), vp + K2 * inn, 1e-12);
  const Matrix& P = kf.augmentedCovariance();
  EXPECT_NEAR(P(0, 0), Pp11 - K1 * c * Pp11, 1e-12);
  EXPECT_NEAR(P(0, 1), Pp12 - K1 * c * Pp12, 1e-12);
  EXPECT_NEAR(P(1, 0), P(0, 1), 1e-15);
  EXPECT_NEAR(P(1, 1), Pp22 - K2 * c * Pp12, 1e-12);
}

TEST(AugmentedKalman, IsDiscretisedLikeThePlantSimulator) {
  const LinearSystem plant = test::paperPlant().sys;
  AugmentedKalman kf(plant, {});
  Matrix BD(3, 2);
  BD << plant.B, plant.D;
  for (double h : {0.01, 0.037}) {
    const DiscreteStep ref = discretize(plant.A, BD, h);  // what SampledPlant steps with
    const AugmentedKalman::Model& md = kf.model(h);
    EXPECT_LT((md.Phi.topLeftCorner(3, 3) - ref.Phi).norm(), 1e-14);
    EXPECT_LT((md.Phi.topRightCorner(3, 1) - ref.Gamma0.rightCols(1)).norm(), 1e-14);
    EXPECT_LT((md.Gamma.topRows(3) - ref.Gamma0.leftCols(1)).norm(), 1e-14);
    EXPECT_EQ(md.Phi(3, 3), 1.0);
    EXPECT_EQ(md.Gamma(3, 0), 0.0);
  }
}

TEST(Dare, ScalarSolutionIsTheRootOfTheQuadratic) {
  // x = a²x - (abx)²/(r + b²x) + q  ⇔  b²x² + (r(1 - a²) - qb²) x - qr = 0.
  const double a = 1.2, b = 0.7, q = 0.3, r = 0.5;
  const double beta = r * (1 - a * a) - q * b * b;
  const double x = (-beta + std::sqrt(beta * beta + 4 * b * b * q * r)) / (2 * b * b);
  const DareSolution sol = solveDare(rows({{a}}), rows({{b}}), rows({{q}}), rows({{r}}));
  EXPECT_NEAR(sol.X(0, 0), x, 1e-12 * x);
  expectErrorNaming("DARE R", [] { solveDare(rows({{1.0}}), rows({{1.0}}), rows({{1.0}}), rows({{1, 0}})); });
}

TEST(AugmentedKalman, SteadyCovarianceSolvesTheDare) {
  // Paper plant at 100 Hz, σ = 0.05, q_v = 10: P_{k|k} of the recursion (the data do not
  // enter it) against the posterior of the DARE's prior P = Φ P Φᵀ - ΦPHᵀ(HPHᵀ + R)⁻¹HPΦᵀ + Q.
  const LinearSystem plant = test::paperPlant().sys;
  const double h = 0.01, sigma = 0.05;
  AugmentedKalman kf(plant, {10.0, 1.0, sigma});
  kf.reset(Vector::Zero(3), paperP0());
  const Vector u = vec({0.0}), y = vec({0.0, 0.0});
  for (int k = 0; k <= 5000; ++k) ASSERT_NE(kf.step({k * h, u, y}).status, SampleStatus::kRejected);
  const AugmentedKalman::Model md = kf.model(h);
  Matrix H = Matrix::Zero(2, 4);
  H.leftCols(3) = plant.C;
  const Matrix R = sigma * sigma * Matrix::Identity(2, 2);
  const Matrix X = solveDare(md.Phi.transpose(), H.transpose(), md.Q, R).X;
  const Matrix P_post = X - X * H.transpose() * (H * X * H.transpose() + R).inverse() * H * X;
  EXPECT_LT((kf.augmentedCovariance() - P_post).norm(), 1e-9 * P_post.norm())
      << kf.augmentedCovariance() << "\n\n" << P_post;
}

TEST(GillijnsDeMoor, ScalarPlantIsTheClosedForm) {
  // n = p = m = 1: M = 1/(c g) and K = 0 (no output left over), so x̂ = y/c, P = σ²/c²,
  // d̂ = (y - c (e x̂ + Γ_u u))/(c g), P^d = R̃/(c g)², R̃ = c² e² P_{0|0} + σ².
  const double a = -0.7, b = 0.5, c = 2.0, d = 1.3, sigma = 0.1, h = 0.05;
  GillijnsDeMoor gdm(scalarPlant(a, b, c, d), sigma);
  gdm.reset(vec({0.3}), rows({{0.6}}));
  ASSERT_EQ(gdm.step({0.0, Vector(), vec({1.0})}).status, SampleStatus::kInitialized);
  const double x0 = gdm.estimate()(0), S0 = c * c * 0.6 + sigma * sigma, P00 = 0.6 - 0.36 * c * c / S0;
  EXPECT_NEAR(x0, 0.3 + 0.6 * c / S0 * (1.0 - c * 0.3), 1e-12);
  EXPECT_NEAR(gdm.covariance()(0, 0), P00, 1e-12);
  ASSERT_EQ(gdm.step({h, vec({0.2}), vec({0.9})}).status, SampleStatus::kFlowed);
  const double e = std::exp(a * h), g = d * (e - 1) / a, gu = b * (e - 1) / a;
  EXPECT_NEAR(gdm.estimate()(0), 0.9 / c, 1e-12);
  EXPECT_NEAR(gdm.covariance()(0, 0), sigma * sigma / (c * c), 1e-12);
  EXPECT_NEAR(gdm.unknownInputEstimate()(0), (0.9 - c * (e * x0 + gu * 0.2)) / (c * g), 1e-10);
  const double Rt = c * c * e * e * P00 + sigma * sigma;
  EXPECT_NEAR(gdm.unknownInputCovariance()(0, 0), Rt / (c * c * g * g), 1e-9);
}

TEST(GillijnsDeMoor, NoiseFreeSamplesGiveTheStateAndTheHeldInput) {
  // Paper plant at 100 Hz, x(0) = (-5, -5, 10), x̂(0) = 0, v = 0.5 sin 2t + 0.2 with a unit
  // step at 0.5 s: after a few samples x̂ = x and d̂_{k-1} = v(t_{k-1}) (v held over the step).
  const LinearSystem plant = test::paperPlant().sys;
  const double h = 0.01;
  SampledPlant sim(plant, h, vec({-5, -5, 10}));
  GillijnsDeMoor gdm(plant, 0.0);
  gdm.reset(Vector::Zero(3), paperP0());
  double worst_x = 0.0, worst_d = 0.0;
  for (int k = 0; k <= 300; ++k) {
    const Vector u = vec({std::sin(0.3 * (k - 1) * h)});
    if (k > 0) sim.step(u, vec({paperV((k - 1) * h)}));
    ASSERT_NE(gdm.step({k * h, u, sim.output()}).status, SampleStatus::kRejected) << k;
    if (k < 5) continue;
    worst_x = std::max(worst_x, (gdm.estimate() - sim.state()).norm());
    worst_d = std::max(worst_d, std::abs(gdm.unknownInputEstimate()(0) - paperV((k - 1) * h)));
  }
  EXPECT_LT(worst_x, 1e-8);
  EXPECT_LT(worst_d, 1e-6);
}

TEST(GillijnsDeMoor, FollowsAVaryingSampleInterval) {
  // Stamps jittered in [5, 15] ms: each interval re-discretised, still exact without noise.
  const LinearSystem plant = test::paperPlant().sys;
  Matrix BD(3, 2);
  BD << plant.B, plant.D;
  GillijnsDeMoor gdm(plant, 0.0);
  gdm.reset(Vector::Zero(3), paperP0());
  Vector x = vec({-5, -5, 10});
  double t = 0.0, worst = 0.0;
  for (int k = 0; k <= 200; ++k) {
    const double h = 0.005 + 0.01 * std::fabs(std::sin(1.7 * k));
    const Vector u = vec({std::cos(t)});
    if (k > 0) {
      x = discretize(plant.A, BD, h).Phi * x + discretize(plant.A, BD, h).Gamma0 * vec({u(0), paperV(t)});
      t += h;
    }
    ASSERT_NE(gdm.step({t, u, plant.C * x}).status, SampleStatus::kRejected);
    if (k >= 5) worst = std::max(worst, (gdm.estimate() - x).norm());
  }
  EXPECT_LT(worst, 1e-8);
}

// max_k ‖x̂_GDM - x̂_KF‖ and max_k ‖P_GDM - P_KF‖/‖P_KF‖ over 4 s of noisy samples (σ = 0.05),
// the Kalman filter's d white of variance λ (process noise λ G Gᵀ, G = Γ_v).
std::pair<double, double> gdmVersusDiffuseKalman(double lambda) {
  const LinearSystem plant = test::paperPlant().sys;
  const double h = 0.01, sigma = 0.05;
  SampledPlant sim(plant, h, vec({-5, -5, 10}), sigma, 7);
  GillijnsDeMoor gdm(plant, sigma);
  gdm.reset(Vector::Zero(3), paperP0());
  Matrix BD(3, 2);
  BD << plant.B, plant.D;
  const DiscreteStep st = discretize(plant.A, BD, h);
  const Matrix G = st.Gamma0.rightCols(1), C = plant.C, R = sigma * sigma * Matrix::Identity(2, 2);
  Vector x = Vector::Zero(3);
  Matrix P = paperP0();
  double worst_x = 0.0, worst_P = 0.0;
  for (int k = 0; k <= 400; ++k) {
    const Vector u = vec({std::sin(0.3 * (k - 1) * h)});
    if (k > 0) {
      sim.step(u, vec({paperV((k - 1) * h)}));
      x = st.Phi * x + st.Gamma0.leftCols(1) * u;
      P = st.Phi * P * st.Phi.transpose() + lambda * G * G.transpose();
    }
    const Vector y = sim.output();
    const Matrix K = P * C.transpose() * (C * P * C.transpose() + R).inverse();
    x += K * (y - C * x);
    P = (Matrix::Identity(3, 3) - K * C) * P;
    P = 0.5 * (P + P.transpose()).eval();
    EXPECT_NE(gdm.step({k * h, u, y}).status, SampleStatus::kRejected);
    if (k == 0) continue;
    worst_x = std::max(worst_x, (gdm.estimate() - x).norm());
    worst_P = std::max(worst_P, (gdm.covariance() - P).norm() / P.norm());
  }
  return {worst_x, worst_P};
}

TEST(GillijnsDeMoor, IsTheLimitOfTheKalmanFilterWhoseInputIsWhiteOfHugeVariance) {
  // The minimum-variance unbiased filter is the λ → ∞ limit of the Kalman filter with d
  // white of variance λ I: the gap closes as 1/λ (measured: x̂ 9.3e-5 at λ = 1e6, 9.3e-7
  // at 1e8; P 2.5e-5 and 2.5e-7 relative).
  const auto [x6, P6] = gdmVersusDiffuseKalman(1e6);
  const auto [x8, P8] = gdmVersusDiffuseKalman(1e8);
  EXPECT_LT(x8, 2e-6);
  EXPECT_LT(P8, 1e-6);
  EXPECT_NEAR(x6 / x8, 100.0, 10.0);
  EXPECT_NEAR(P6 / P8, 100.0, 10.0);
}

TEST(GillijnsDeMoor, NeedsRankCDEqualToRankD) {
  LinearSystem plant = test::paperPlant().sys;
  plant.D = vec({0, 1, 0});  // v enters x2 only, which y does not see in one step: C D = 0
  try {
    GillijnsDeMoor gdm(plant, 0.05);
    FAIL() << "rank(C D) = 0 < rank(D) = 1 accepted";
  } catch (const Error& err) {
    EXPECT_EQ(err.kind(), ErrorKind::kRank);
    EXPECT_EQ(err.field(), "D");
  }
  expectErrorNaming("D", [&] { KalmanBaselines(plant, {KalmanMode::kGdm}, 0.0); });
  EXPECT_NO_THROW(KalmanBaselines(plant, {KalmanMode::kAugmented}, 0.0));
}

TEST(KalmanBaselines, BothBeatTheCuioSteadyRmsUnderNoise) {
  // Paper example, 100 Hz, σ = 0.05, 60 s, v = 0.5 sin 2t + 0.2 (doc/kalman.md).
  const ObserverConfig config = test::paperObserver();
  SimulationOptions o;
  o.x0 = vec({-5, -5, 10});
  o.box_lower = test::paperOptions().box_lower;
  o.box_upper = test::paperOptions().box_upper;
  o.t_end = 60.0;
  o.record = false;
  o.v = [](double t) { return vec({0.5 * std::sin(2.0 * t) + 0.2}); };
  SamplingOptions s;
  s.sample_rate = 100.0;
  s.noise_sigma = 0.05;
  s.kalman.mode = KalmanMode::kBoth;
  const SimulationResult r = simulateSampled(config, o, s);
  ASSERT_TRUE(r.kalman && r.gdm);
  // measured (seed 1): C-UIO 0.1004, augmented 0.0211 (q_v = 1), Gillijns-De Moor 0.0520
  EXPECT_LT(r.kalman->steady_rms, 0.35 * r.baseline.steady_rms);
  EXPECT_LT(r.gdm->steady_rms, 0.7 * r.baseline.steady_rms);
  EXPECT_GT(r.kalman->steady_rms, 0.0);
}

TEST(KalmanBaselines, RestartWithTheEstimatorAndSkipWhatItRejects) {
  const ObserverConfig config = test::paperObserver();
  SampledEstimator est(config, test::paperOptions());
  KalmanBaselines kb(config.plant, {KalmanMode::kBoth}, 0.0);
  const Vector u = vec({0.0});
  const auto feed = [&](const Sample& s) {
    const EstimatorStep step = est.process(s);
    kb.follow(est, s, step);
    return step;
  };
  for (int k = 0; k < 3; ++k) feed({0.01 * k, u, vec({-5, 10})});
  const Vector kf_before = kb.augmented()->estimate(), gdm_before = kb.gdm()->estimate();
  EXPECT_EQ(feed({0.05, u, vec({kNaN, 10})}).status, SampleStatus::kRejected);
  EXPECT_EQ(kb.augmented()->estimate(), kf_before);
  EXPECT_EQ(kb.gdm()->estimate(), gdm_before);
  // A gap restarts the estimator, and the filters from x̂(0) and the box's P0 with it.
  const Sample late{5.0, u, vec({-4.0, 9.0})};
  ASSERT_EQ(feed(late).reason, RejectReason::kGap);
  AugmentedKalman fresh(config.plant, {});
  fresh.reset(Vector::Zero(3), paperP0());
  fresh.step(late);
  EXPECT_LT((kb.augmented()->estimate() - fresh.estimate()).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(kb.gdm()->lastTime(), 5.0);
}

// The filters start where the estimator does (from_output: x̂(0) = c + C⁺(y(0) - C c), here
// (y_1, 0, y_2) on the box [-20, 20]³) and take σ in use: with auto 0 (kMinMeasurementVariance)
// until σ̂ is valid, then σ̂.
TEST(KalmanBaselines, FollowTheEstimatorsStartAndItsSigmaInUse) {
  const ObserverConfig config = test::paperObserver();
  EstimatorOptions o = test::paperOptions();
  o.x_hat0_mode = InitialEstimate::kFromOutput;
  o.box_lower = Vector::Constant(3, -20.0);
  o.box_upper = Vector::Constant(3, 20.0);
  o.noise_sigma_auto = true;
  SampledEstimator est(config, o);
  KalmanBaselines kb(config.plant, {KalmanMode::kAugmented}, 0.0);
  const Sample first{0.0, vec({0.0}), vec({-4.0, 9.0})};
  kb.follow(est, first, est.process(first));
  AugmentedKalman fresh(config.plant, {});
  fresh.reset(vec({-4.0, 0.0, 9.0}), initialCovariance(vec({-4.0, 0.0, 9.0}), o.box_lower, o.box_upper));
  fresh.step(first);
  EXPECT_LT((kb.augmented()->estimate() - fresh.estimate()).norm(), 1e-12);
  EXPECT_EQ(kb.augmented()->measurementVariance(), kMinMeasurementVariance);
  // 20 s of noisy samples (σ = 0.05): σ̂ becomes valid and is the filter's σ from then on.
  est.reinitialize();
  SampledPlant plant(config.plant, 0.01, vec({-5, -5, 10}), 0.05, 2);
  Vector u_prev;
  for (long k = 0; k <= 2000; ++k) {
    const Sample s{1.0 + k / 100.0, u_prev, plant.output()};
    kb.follow(est, s, est.process(s));
    u_prev = vec({std::sin(k / 100.0)});
    plant.step(u_prev, vec({0.2}));
  }
  ASSERT_TRUE(est.noiseSigmaEstimateValid());
  EXPECT_NEAR(est.noiseSigmaEstimate() / 0.05, 1.0, 0.15);
  EXPECT_EQ(kb.augmented()->measurementVariance(), est.noiseSigmaEstimate() * est.noiseSigmaEstimate());
}

TEST(SampleFilter, RejectsBadSamplesWithAReasonAndKeepsItsState) {
  const LinearSystem plant = test::paperPlant().sys;
  AugmentedKalman kf(plant, {});
  EXPECT_EQ(kf.step({0.0, Vector(), vec({0, 0})}).status, SampleStatus::kRejected);  // no prior
  kf.reset(Vector::Zero(3), paperP0());
  ASSERT_EQ(kf.step({0.0, Vector(), vec({-5, 10})}).status, SampleStatus::kInitialized);
  ASSERT_EQ(kf.step({0.01, vec({0.0}), vec({-5, 10})}).status, SampleStatus::kFlowed);
  const Vector x = kf.estimate();
  const Matrix P = kf.augmentedCovariance();
  const struct {
    Sample s;
    RejectReason reason;
  } bad[] = {{{0.02, vec({0.0}), vec({kNaN, 10})}, RejectReason::kOutputNonFinite},
             {{0.02, vec({0.0}), vec({1, 2, 3})}, RejectReason::kOutputSize},
             {{0.02, vec({kNaN}), vec({-5, 10})}, RejectReason::kInputNonFinite},
             {{0.02, vec({0.0, 1.0}), vec({-5, 10})}, RejectReason::kInputSize},
             {{0.02, Vector(), vec({-5, 10})}, RejectReason::kInputMissing},
             {{0.01, vec({0.0}), vec({-5, 10})}, RejectReason::kStampNotIncreasing},
             {{kNaN, vec({0.0}), vec({-5, 10})}, RejectReason::kStampNonFinite},
             {{1e300, vec({0.0}), vec({-5, 10})}, RejectReason::kNumerical}};
  for (const auto& b : bad) {
    const FilterStep step = kf.step(b.s);
    EXPECT_EQ(step.status, SampleStatus::kRejected) << toString(b.reason);
    EXPECT_EQ(step.reason, b.reason) << step.detail;
    EXPECT_FALSE(step.detail.empty());
    EXPECT_EQ(kf.estimate(), x) << toString(b.reason);
    EXPECT_EQ(kf.augmentedCovariance(), P) << toString(b.reason);
  }
  EXPECT_FALSE(kf.initialized());  // the numerical failure: reset() to restart
  kf.reset(Vector::Zero(3), paperP0());
  EXPECT_EQ(kf.step({2.0, Vector(), vec({-5, 10})}).status, SampleStatus::kInitialized);
}

TEST(SampleFilter, BadOptionsAndPriorsNameTheField) {
  const LinearSystem plant = test::paperPlant().sys;
  expectErrorNaming("q_v", [&] { AugmentedKalman(plant, {0.0, 1.0, 0.0}); });
  expectErrorNaming("q_v", [&] { AugmentedKalman(plant, {kNaN, 1.0, 0.0}); });
  expectErrorNaming("v_variance0", [&] { AugmentedKalman(plant, {1.0, -1.0, 0.0}); });
  expectErrorNaming("noise_sigma", [&] { AugmentedKalman(plant, {1.0, 1.0, -0.1}); });
  expectErrorNaming("noise_sigma", [&] { GillijnsDeMoor(plant, kNaN); });
  expectErrorNaming("kalman", [] { kalmanModeFromString("kf"); });
  EXPECT_EQ(kalmanModeFromString("gdm"), KalmanMode::kGdm);
  GillijnsDeMoor gdm(plant, 0.0);
  expectErrorNaming("x_hat0", [&] { gdm.reset(Vector::Zero(2), paperP0()); });
  expectErrorNaming("P0", [&] { gdm.reset(Vector::Zero(3), Matrix::Identity(2, 2)); });
  expectErrorNaming("P0", [&] { gdm.reset(Vector::Zero(3), rows({{1, 2, 0}, {0, 1, 0}, {0, 0, 1}})); });
  expectErrorNaming("P0", [&] { gdm.reset(Vector::Zero(3), -Matrix::Identity(3, 3)); });
  SamplingOptions s;
  s.kalman.mode = KalmanMode::kBoth;
  expectErrorNaming("kalman", [&] { s.validate(); });  // no sample rate
}

TEST(KalmanFlags, SimulateAndReplayTakeThemAndRefuseBadOnesNamingTheFlag) {
  const std::string dir = ::testing::TempDir(), obs = test::sourcePath("config/paper_example_observer.yaml");
  const std::string sim = "simulate " + obs + " --x0=-5,-5,10 --box-lower=-5,-5,10 --box-upper=-5,5,10 --t-end=2 --json ";
  const struct { const char* args; const char* flag; } cases[] = {
      {"--sample-rate=100 --kalman=kf", "--kalman"},
      {"--kalman=both", "--kalman"},  // the exact path has no samples
      {"--sample-rate=100 --q-v=0", "--q-v"},
      {"--sample-rate=100 --q-v=nan", "--q-v"},
  };
  for (const auto& c : cases) {
    const test::ToolRun r = test::runDesignTool(sim + c.args, dir);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.flag), std::string::npos) << c.args << ": " << r.err;
  }
  const test::ToolRun ok = test::runDesignTool(sim + "--sample-rate=100 --noise-sigma=0.05 --transient=1 --kalman=gdm --q-v=3", dir);
  ASSERT_EQ(ok.code, 0) << ok.err;
  const auto j = nlohmann::json::parse(ok.out);
  EXPECT_EQ(j["kalman"]["mode"], "gdm");
  EXPECT_EQ(j["kalman"]["q_v"], 3.0);
  EXPECT_FALSE(j["kalman"].contains("augmented"));
  EXPECT_GT(j["kalman"]["gdm"]["steady_rms"].get<double>(), 0.0);
  EXPECT_FALSE(test::runDesignTool(sim, dir).out.find("\"kalman\"") != std::string::npos);  // exact path
  // replay: the columns before resets,reason, and the last estimates in the JSON
  const std::string samples = dir + "/kalman_samples.csv", out = dir + "/kalman_replay.csv";
  {
    std::ofstream f(samples);
    f << "t,u_1,y_1,y_2\n";
    for (int k = 0; k <= 100; ++k) f << 0.01 * k << ",0," << -5 * std::exp(-0.01 * k) << ",10\n";
  }
  const test::ToolRun rep = test::runDesignTool("replay " + obs + " --samples=" + samples +
                                                " --box-lower=-5,-5,10 --box-upper=-5,5,10 --json --csv=" + out, dir);
  ASSERT_EQ(rep.code, 0) << rep.err;
  const auto rj = nlohmann::json::parse(rep.out);
  EXPECT_EQ(rj["kalman"]["mode"], "both");
  EXPECT_EQ(rj["x_hat_kf"].size(), 3u);
  EXPECT_EQ(rj["v_hat_gdm"].size(), 1u);
  std::string header;
  std::getline(std::ifstream(out), header);
  EXPECT_EQ(header, "t,x_hat_1,x_hat_2,x_hat_3,x_hat_baseline_1,x_hat_baseline_2,x_hat_baseline_3,"
                    "x_lower_1,x_lower_2,x_lower_3,x_upper_1,x_upper_2,x_upper_3,x_lower_baseline_1,"
                    "x_lower_baseline_2,x_lower_baseline_3,x_upper_baseline_1,x_upper_baseline_2,x_upper_baseline_3,"
                    "x_hat_kf_1,x_hat_kf_2,x_hat_kf_3,x_hat_gdm_1,x_hat_gdm_2,x_hat_gdm_3,v_hat_gdm_1,"
                    "v_hat_1,residual_1,residual_2,residual_threshold,fault,resets,reason");
  const test::ToolRun none = test::runDesignTool("replay " + obs + " --samples=" + samples +
                                                 " --box-lower=-5,-5,10 --box-upper=-5,5,10 --kalman=none --json", dir);
  ASSERT_EQ(none.code, 0) << none.err;
  EXPECT_FALSE(nlohmann::json::parse(none.out).contains("x_hat_kf"));
  const test::ToolRun bad = test::runDesignTool("replay " + obs + " --samples=" + samples +
                                                " --box-lower=-5,-5,10 --box-upper=-5,5,10 --q-v=-1", dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--q-v"), std::string::npos) << bad.err;
}

TEST(KalmanFlags, EvaluateAveragesTheBaselinesOverTheTrials) {
  const std::string dir = ::testing::TempDir();
  const test::ToolRun r = test::runDesignTool(
      "evaluate " + test::sourcePath("config/paper_example_observer.yaml") +
          " --trials=3 --quiet --json --sample-rate=100 --noise-sigma=0.05", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto law = nlohmann::json::parse(r.out)["laws"][0];
  EXPECT_LT(law["avg_steady_rms_kalman"].get<double>(), 0.5 * law["avg_steady_rms_baseline"].get<double>());
  EXPECT_LT(law["avg_steady_rms_gdm"].get<double>(), law["avg_steady_rms_baseline"].get<double>());
  EXPECT_LT(law["avg_transient_l2_kalman"].get<double>(), law["avg_transient_l2_baseline"].get<double>());
  const test::ToolRun off = test::runDesignTool(
      "evaluate " + test::sourcePath("config/paper_example_observer.yaml") +
          " --trials=2 --quiet --json --sample-rate=100 --kalman=none", dir);
  ASSERT_EQ(off.code, 0) << off.err;
  EXPECT_FALSE(nlohmann::json::parse(off.out)["laws"][0].contains("avg_steady_rms_kalman"));
  const test::ToolRun bad = test::runDesignTool(
      "evaluate " + test::sourcePath("config/paper_example_observer.yaml") + " --trials=2 --quiet --kalman=gdm", dir);
  EXPECT_EQ(bad.code, 2);  // no sample rate
  EXPECT_NE(bad.err.find("--kalman"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace reset_uio
