// The discrete-time C-UIO of sampled data (UIO-Cond_d): a closed-form hand case, the error
// recursion, deadbeat exactness, the minimum-variance gain against the Gillijns-De Moor
// filter's steady covariance, the discrete Theorem 1 and its jitter cover, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "paper_fixture.h"
#include "reset_uio/core/baselines/gillijns_de_moor.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/design/discrete_uio_design.h"
#include "reset_uio/core/design/lmi_design.h"
#include "reset_uio/core/numerics/discretization.h"
#include "reset_uio/core/simulation/sampled_plant.h"

using namespace reset_uio;
using test::expectErrorNaming;
using test::kindOf;
using test::rows;

namespace {

Vector vec(std::initializer_list<double> v) {
  Vector out(static_cast<long>(v.size()));
  long i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

double paperV(double t) { return 0.5 * std::sin(2.0 * t) + 0.2 + (t >= 0.5 ? 1.0 : 0.0); }

// x1' = -x1 + v, x2' = -2 x2, y = x: Γ_v = (g, 0), so with Y = 0, E = -diag(1, 0),
// M = diag(0, 1), MΦ = diag(0, a), a = e^{-2h}, J = I + CE = diag(0, 1).
LinearSystem decoupledPlant() {
  return {rows({{-1, 0}, {0, -2}}), rows({{0}, {1}}), Matrix::Identity(2, 2), rows({{1}, {0}})};
}

DiscreteGainSpec gainOf(DiscreteGainSpec::Method method, double sigma = 0.05) {
  DiscreteGainSpec g;
  g.method = method;
  g.noise_sigma = vec({sigma});
  return g;
}

// max over k ≥ k0 of ‖x̂_k - x_k‖ for the discrete UIO on the paper plant, noise-free, v the
// paper's input (held over each sample: the plant of the design), x(0) = (-5, 3, 10), z(0) = 0.
double worstErrorAfter(const LinearSystem& sys, const CuioDesign& d, double h, int k0, int samples) {
  SampledPlant sim(sys, h, vec({-5, 3, 10}));
  Vector z = Vector::Zero(3);
  double worst = 0.0;
  for (int k = 0; k < samples; ++k) {
    const Vector u = vec({std::sin(0.3 * k * h)}), y = sim.output();
    const Vector x_hat = z - d.E * y;  // x̂_k = z_k - E y_k
    if (k >= k0) worst = std::max(worst, (x_hat - sim.state()).norm());
    z = d.N * z + d.G * u + d.L * y;   // (C-Obs_d)
    sim.step(u, vec({paperV(k * h)}));
  }
  return worst;
}

}  // namespace

TEST(ZohDiscretize, IsTheExactStepOfBAndD) {
  const LinearSystem sys = test::paperPlant().sys;
  const LinearSystem d = zohDiscretize(sys, 0.01);
  Matrix BD(3, 2);
  BD << sys.B, sys.D;
  const DiscreteStep st = discretize(sys.A, BD, 0.01);
  EXPECT_LT((d.A - st.Phi).norm(), 1e-15);
  EXPECT_LT((d.B - st.Gamma0.leftCols(1)).norm(), 1e-15);
  EXPECT_LT((d.D - st.Gamma0.rightCols(1)).norm(), 1e-15);
  EXPECT_EQ(d.C, sys.C);
  expectErrorNaming("h", [&] { zohDiscretize(sys, 0.0); });
  expectErrorNaming("h", [&] { zohDiscretize(sys, std::nan("")); });
}

TEST(DiscreteCuio, HandCaseLqrAndDeadbeatAreTheClosedForms) {
  const double h = 0.1, a = std::exp(-2.0 * h);
  const LinearSystem sys = decoupledPlant();
  const Matrix Y = Matrix::Zero(2, 2);
  // Dual DARE, Q = R = I, decoupled: x₁ (MΦ = 0) X = 1, K = 0; x₂: X² - a²X - 1 = 0, K = aX/(1+X).
  const CuioDesign lqr = designDiscreteCuio(sys, h, Y, gainOf(DiscreteGainSpec::Method::kLqr));
  const double X = 0.5 * (a * a + std::sqrt(a * a * a * a + 4.0));
  EXPECT_LT((lqr.E - rows({{-1, 0}, {0, 0}})).norm(), 1e-12);
  EXPECT_LT((lqr.M - rows({{0, 0}, {0, 1}})).norm(), 1e-12);
  EXPECT_LT((lqr.K - rows({{0, 0}, {0, a * X / (1 + X)}})).norm(), 1e-10);
  EXPECT_LT((lqr.N - rows({{0, 0}, {0, a / (1 + X)}})).norm(), 1e-10);
  EXPECT_LT((lqr.L - rows({{0, 0}, {0, a * X / (1 + X)}})).norm(), 1e-10);  // L = KJ - MΦE
  // Deadbeat with C = I: K = MΦ, N = 0.
  const CuioDesign db = designDiscreteCuio(sys, h, Y, gainOf(DiscreteGainSpec::Method::kDeadbeat));
  EXPECT_LT((db.K - rows({{0, 0}, {0, a}})).norm(), 1e-12);
  EXPECT_LT(db.N.norm(), 1e-12);
  // Minimum variance: no process noise reaches x₂ (MΦE = 0), so the quiet K = 0 is optimal
  // and cov(e) = E R_w Eᵀ = diag(σ², 0): x̂₁ = y₁ carries the sensor's noise, x̂₂ none.
  const CuioDesign mv = designDiscreteCuio(sys, h, Y, gainOf(DiscreteGainSpec::Method::kMinVariance, 0.1));
  EXPECT_LT(mv.K.norm(), 1e-8);
  const Matrix cov = discreteErrorCovariance(mv, sys.C, 0.01 * Matrix::Identity(2, 2));
  EXPECT_LT((cov - rows({{0.01, 0}, {0, 0}})).norm(), 1e-10);
}

TEST(DiscreteCuio, ErrorObeysTheRecursionWhateverUAndVAre) {
  // ε_{k+1} = N ε_k + L w_k: noise-free e_k = N^k e_0, and the identities hold on sys_d.
  const PlantConfig plant = test::paperPlant();
  const double h = 0.01;
  const CuioDesign d = designDiscreteCuio(plant.sys, h, plant.Y, gainOf(DiscreteGainSpec::Method::kLqr));
  const LinearSystem sys_d = zohDiscretize(plant.sys, h);
  EXPECT_LT((d.M * sys_d.D).norm(), 1e-12);                             // MΓ_v = 0
  EXPECT_LT((d.L * sys_d.C - d.M * sys_d.A + d.N * d.M).norm(), 1e-12);  // LC - MΦ + NM = 0
  EXPECT_TRUE(isSchur(d.N));
  SampledPlant sim(plant.sys, h, vec({-5, 3, 10}));
  Vector z = Vector::Zero(3), eps = z - d.M * sim.state();
  for (int k = 0; k < 200; ++k) {
    const Vector y = sim.output();
    z = d.N * z + d.G * vec({std::cos(k * h)}) + d.L * y;
    sim.step(vec({std::cos(k * h)}), vec({paperV(k * h)}));
    eps = (d.N * eps).eval();
  }
  EXPECT_LT((z - d.M * sim.state() - eps).norm(), 1e-9 * std::max(1.0, eps.norm()));
}

TEST(DiscreteCuio, DeadbeatIsExactAfterTheStructuresSamples) {
  // Paper plant, 100 Hz: N nilpotent where (C, MΦ) lets it move; noise-free x̂ = x from k = n.
  const PlantConfig plant = test::paperPlant();
  const double h = 0.01;
  const CuioDesign d = designDiscreteCuio(plant.sys, h, plant.Y, gainOf(DiscreteGainSpec::Method::kDeadbeat));
  Matrix Nk = Matrix::Identity(3, 3);
  for (int k = 0; k < 3; ++k) Nk = (Nk * d.N).eval();
  EXPECT_LT(Nk.norm(), 1e-9) << d.N;
  EXPECT_LT(worstErrorAfter(plant.sys, d, h, 3, 300), 1e-9);
  EXPECT_GT(worstErrorAfter(plant.sys, d, h, 0, 300), 1.0);  // the initial error was large
}

TEST(DiscreteCuio, MinimumVarianceGainReachesTheGillijnsDeMoorFloor) {
  // The steady cov(e) of the minimum-variance K (Lyapunov, independent of the DARE) against
  // the unbiased minimum-variance filter's P_{k|k} after 20 s of its own recursion.
  const PlantConfig plant = test::paperPlant();
  const double h = 0.01, sigma = 0.05;
  const Matrix R_w = sigma * sigma * Matrix::Identity(2, 2);
  const CuioDesign mv = designDiscreteCuio(plant.sys, h, plant.Y, gainOf(DiscreteGainSpec::Method::kMinVariance, sigma));
  const Matrix cov = discreteErrorCovariance(mv, plant.sys.C, R_w);
  GillijnsDeMoor gdm(plant.sys, sigma);
  gdm.reset(Vector::Zero(3), 25.0 * Matrix::Identity(3, 3));
  for (int k = 0; k <= 2000; ++k) ASSERT_NE(gdm.step({k * h, vec({0.0}), vec({0.0, 0.0})}).status, SampleStatus::kRejected);
  const double rms_uio = std::sqrt(cov.trace() / 3.0), rms_gdm = std::sqrt(gdm.covariance().trace() / 3.0);
  EXPECT_LT(rms_uio, 1.02 * rms_gdm) << rms_uio << " vs GDM " << rms_gdm;
  EXPECT_GT(rms_uio, 0.98 * rms_gdm) << rms_uio << " vs GDM " << rms_gdm;
  // The continuous LQR gain of the paper, on the same samples, sits far above (2x here).
  const CuioDesign lqr = designDiscreteCuio(plant.sys, h, plant.Y, gainOf(DiscreteGainSpec::Method::kLqr));
  EXPECT_GT(discreteErrorCovariance(lqr, plant.sys.C, R_w).trace(), 1.5 * cov.trace());
  // A local minimum of trace cov(e) in K: no entry's ±1 % moves it down.
  for (long i = 0; i < mv.K.size(); ++i)
    for (double s : {-1.0, 1.0}) {
      Matrix K = mv.K;
      K(i) += s * 0.01 * std::max(0.01, std::abs(K(i)));
      DiscreteGainSpec given;
      given.method = DiscreteGainSpec::Method::kGiven;
      given.K = K;
      const CuioDesign other = designDiscreteCuio(plant.sys, h, mv.Y, given);
      EXPECT_GE(discreteErrorCovariance(other, plant.sys.C, R_w).trace(), cov.trace() * (1.0 - 1e-9)) << i;
    }
  // σ scaled by a common factor: the same K.
  const CuioDesign mv10 = designDiscreteCuio(plant.sys, h, plant.Y, gainOf(DiscreteGainSpec::Method::kMinVariance, 0.5));
  EXPECT_LT((mv10.K - mv.K).norm(), 1e-6 * std::max(1.0, mv.K.norm()));
  EXPECT_LT((mv10.Y - mv.Y).norm(), 1e-4 * std::max(1.0, mv.Y.norm()));
  RecordProperty("rms_uio", std::to_string(rms_uio));
  RecordProperty("spectral_radius_N", std::to_string(spectralRadius(mv.N)));
  std::cout << "min-variance discrete UIO: RMS " << rms_uio << " (GDM " << rms_gdm << "), rho(N) "
            << spectralRadius(mv.N) << ", |K| " << mv.K.norm() << ", Y\n" << mv.Y << "\n";
}

TEST(DiscreteCuio, AtAnotherPeriodKeepsEMKAndWarnsOfTheLeak) {
  const PlantConfig plant = test::paperPlant();
  const CuioDesign d = designDiscreteCuio(plant.sys, 0.01, plant.Y, gainOf(DiscreteGainSpec::Method::kMinVariance));
  const CuioDesign same = discreteCuioAt(plant.sys, d, 0.01);
  EXPECT_LT((same.N - d.N).norm(), 1e-14);
  EXPECT_TRUE(same.warnings.empty());
  const CuioDesign slow = discreteCuioAt(plant.sys, d, 0.012);
  EXPECT_EQ(slow.K, d.K);
  EXPECT_EQ(slow.M, d.M);
  EXPECT_LT((slow.N - (d.M * zohDiscretize(plant.sys, 0.012).A - d.K * plant.sys.C)).norm(), 1e-14);
  ASSERT_EQ(slow.warnings.size(), 1u);
  EXPECT_NE(slow.warnings[0].find("Gamma_v"), std::string::npos);
}

TEST(DiscreteCuio, RejectsBadInputNamingTheField) {
  const PlantConfig plant = test::paperPlant();
  expectErrorNaming("h", [&] { designDiscreteCuio(plant.sys, -0.01, plant.Y, gainOf(DiscreteGainSpec::Method::kLqr)); });
  DiscreteGainSpec bad = gainOf(DiscreteGainSpec::Method::kMinVariance);
  bad.noise_sigma = vec({0.05, 0.05, 0.05});
  expectErrorNaming("noise_sigma", [&] { designDiscreteCuio(plant.sys, 0.01, plant.Y, bad); });
  bad.noise_sigma = vec({0.05, std::nan("")});
  expectErrorNaming("noise_sigma[1]", [&] { designDiscreteCuio(plant.sys, 0.01, plant.Y, bad); });
  bad.noise_sigma = vec({0.0});
  expectErrorNaming("noise_sigma[0]", [&] { designDiscreteCuio(plant.sys, 0.01, plant.Y, bad); });
  DiscreteGainSpec given;
  given.method = DiscreteGainSpec::Method::kGiven;
  given.K = Matrix::Zero(3, 3);
  EXPECT_EQ(kindOf([&] { designDiscreteCuio(plant.sys, 0.01, plant.Y, given); }), ErrorKind::kSize);
  given.K = 100.0 * Matrix::Ones(3, 2);  // N far outside the unit disc
  EXPECT_EQ(kindOf([&] { designDiscreteCuio(plant.sys, 0.01, plant.Y, given); }), ErrorKind::kNotHurwitz);
  LinearSystem unseen = plant.sys;  // x2 unstable and invisible: not detectable
  unseen.A = rows({{-1, 0, 0}, {0, 0.5, 0}, {0, 0, -1}});
  expectErrorNaming("(C, M*Phi)", [&] { designDiscreteCuio(unseen, 0.01, plant.Y, gainOf(DiscreteGainSpec::Method::kLqr)); });
}

TEST(DiscreteTheorem1, CertificateReChecksByEigenvaluesAndCoversTheJitter) {
  // Paper plant at 100 Hz ± 20 %: one P, F for the end points and two inner periods; the
  // margins re-checked in double precision at every period, and the gap bound between them.
  const PlantConfig plant = test::paperPlant();
  const double h = 0.01;
  const CuioDesign d = designDiscreteCuio(plant.sys, h, plant.Y, gainOf(DiscreteGainSpec::Method::kLqr));
  Theorem1Data data{d.N, d.M, d.E, plant.sys.C};
  data.periods = jitterPeriods(h, 0.2, 2);
  ASSERT_EQ(data.periods.size(), 4u);
  EXPECT_NEAR(data.periods.front(), 0.008, 1e-15);
  EXPECT_NEAR(data.periods.back(), 0.012, 1e-15);
  for (double hi : data.periods) data.N_samples.push_back(discreteCuioAt(plant.sys, d, hi).N);
  const LmiGridPoint point{0.5, 0.1, 1.0};
  const LmiSolution s = solveTheorem1(data, point);
  ASSERT_TRUE(s.feasible) << s.reason;
  for (size_t i = 0; i < data.periods.size(); ++i) {  // ρ_i P - F - N_iᵀPN_i ≻ 0
    const Matrix& N = data.N_samples[i];
    const Matrix W = std::exp(-point.lambda_f * data.periods[i]) * s.P - data.periods[i] * s.F - N.transpose() * s.P * N;
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix>(0.5 * (W + W.transpose())).eigenvalues().minCoeff(), 0.0) << i;
  }
  EXPECT_GT(s.margins.lmi1, 0.0);
  const JitterCertificate c =
      jitterCertificateGap(plant.sys.A, d.M, data.N_samples, data.periods, s.P, s.F, point.lambda_f);
  EXPECT_NEAR(c.grid_margin, s.margins.lmi1, 1e-12);
  EXPECT_GT(c.remainder_bound, 0.0);
  // A period in a gap, not on the grid: the bound says W ⪰ 0 there, and it is.
  const Matrix Nmid = discreteCuioAt(plant.sys, d, 0.0091).N;
  const Matrix Wmid = std::exp(-point.lambda_f * 0.0091) * s.P - 0.0091 * s.F - Nmid.transpose() * s.P * Nmid;
  const double mid = Eigen::SelfAdjointEigenSolver<Matrix>(0.5 * (Wmid + Wmid.transpose())).eigenvalues().minCoeff();
  if (c.covered) {
    EXPECT_GT(mid, 0.0);
  }
  EXPECT_GE(mid, c.worst_gap - 1e-12);
  // Bad jitter input.
  expectErrorNaming("jitter", [] { jitterPeriods(0.01, 1.0, 2); });
  expectErrorNaming("inner", [] { jitterPeriods(0.01, 0.2, -1); });
  EXPECT_EQ(jitterPeriods(0.01, 0.0, 3).size(), 1u);
  Theorem1Data broken = data;
  broken.N_samples.pop_back();
  expectErrorNaming("N_samples", [&] { solveTheorem1(broken, point); });
  broken = data;
  broken.N_samples[1] = 2.0 * Matrix::Identity(3, 3);
  expectErrorNaming("N_samples[1]", [&] { solveTheorem1(broken, point); });
}

TEST(DiscreteCuio, OptimalGainFindsTheOneStepStartNoiseFree) {
  // (Opt-gain_d) without noise: the error of a start from y(0) lies in ker C (x2 here), where
  // e_1 = MΦ e_0 whatever K is; Y can make it 0, so J = h·trace Stein(N, W₀) comes down to
  // its k = 0 term h·trace W₀, far below the deadbeat gain's (N³ = 0 but N e_0 ≠ 0).
  const PlantConfig plant = test::paperPlant();
  const double h = 0.01;
  DiscreteGainSpec opt;
  opt.method = DiscreteGainSpec::Method::kOptimal;
  opt.W0 = Matrix::Zero(3, 3);
  opt.W0(1, 1) = 25.0 / 3.0;  // x2 uniform on [-5, 5]
  const CuioDesign d = designDiscreteCuio(plant.sys, h, plant.Y, opt);
  auto J = [&](const CuioDesign& c) {
    Matrix X = opt.W0, term = opt.W0;
    for (int k = 0; k < 2000; ++k) {  // Σ_k N^k W₀ N^kᵀ by its series (independent of the Stein solver)
      term = c.N * term * c.N.transpose();
      X += term;
    }
    return h * X.trace();
  };
  EXPECT_LT(J(d), 1.01 * h * opt.W0.trace()) << d.N;
  EXPECT_LT((d.N * Vector::Unit(3, 1)).norm(), 0.1);
  const CuioDesign db = designDiscreteCuio(plant.sys, h, plant.Y, gainOf(DiscreteGainSpec::Method::kDeadbeat));
  EXPECT_LT(J(d), 0.6 * J(db));  // the deadbeat gain: about twice the one-step start
  // With noise and a large weight it tends to the minimum variance.
  opt.noise_sigma = vec({0.05});
  opt.weight = 1e5;
  const CuioDesign quiet = designDiscreteCuio(plant.sys, h, plant.Y, opt);
  const CuioDesign mv = designDiscreteCuio(plant.sys, h, plant.Y, gainOf(DiscreteGainSpec::Method::kMinVariance));
  const Matrix R_w = 0.0025 * Matrix::Identity(2, 2);
  EXPECT_LT(discreteErrorCovariance(quiet, plant.sys.C, R_w).trace(), 1.1 * discreteErrorCovariance(mv, plant.sys.C, R_w).trace());
  // Bad input named.
  opt.W0 = Matrix::Zero(2, 2);
  expectErrorNaming("uio/gain/W0", [&] { designDiscreteCuio(plant.sys, h, plant.Y, opt); });
  opt.W0 = Matrix::Identity(3, 3);
  opt.weight = -1.0;
  expectErrorNaming("uio/gain/weight", [&] { designDiscreteCuio(plant.sys, h, plant.Y, opt); });
}
