// (R-Obs) jump, the error jump e⁺ = H e, and the exactness of the sampled flow.
#include <gtest/gtest.h>

#include <random>
#include <unsupported/Eigen/MatrixFunctions>

#include "paper_fixture.h"
#include "reset_uio/core/numerics/discretization.h"
#include "reset_uio/core/numerics/metrics.h"
#include "reset_uio/core/observer/reset_observer.h"

using namespace reset_uio;

TEST(ResetObserver, JumpMapsErrorByH) {
  // e⁺ = H e with H = A_R - A_R M + M (error-dynamic), for random A_R, x, Z.
  const ObserverConfig cfg = test::paperObserver();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-3, 3);
  for (int trial = 0; trial < 20; ++trial) {
    const Matrix A_R = Matrix::NullaryExpr(3, 3, [&] { return U(rng); });
    ResetObserver obs(cfg.cuio, cfg.plant.C, A_R);
    const Vector x = Vector::NullaryExpr(3, [&] { return U(rng); });
    const Vector y = cfg.plant.C * x;
    obs.initialize(Vector::NullaryExpr(3, [&] { return U(rng); }), y);
    const Vector e = obs.estimate(y) - x;
    obs.jump(y);
    const Vector e_plus = obs.estimate(y) - x;
    EXPECT_LT((e_plus - jumpMatrixH(A_R, cfg.cuio.M) * e).norm(), 1e-10 * (1 + e.norm()));
  }
}

TEST(ResetObserver, BaselineRefusesJump) {
  const ObserverConfig cfg = test::paperObserver();
  ResetObserver base(cfg.cuio, cfg.plant.C);
  EXPECT_FALSE(base.canReset());
  EXPECT_THROW(base.jump(Vector::Zero(2)), std::exception);
}

TEST(Discretization, FirstOrderHoldIsExactForRamps) {
  // x' = a x + b w with w(s) = w0 + (w1 - w0) s / h, integrated in closed form.
  const double a = -0.7, b = 2.0, h = 0.3, x0 = 1.5, w0 = 0.4, w1 = -1.1;
  const DiscreteStep s = discretize(test::rows({{a}}), test::rows({{b}}), h);
  const double c = (w1 - w0) / h;  // slope
  // x(h) = e^{ah} x0 + b ∫₀ʰ e^{a(h-s)} (w0 + c s) ds
  const double eah = std::exp(a * h);
  const double integral = w0 * (eah - 1) / a + c * ((eah - 1) / (a * a) - h / a);
  const double exact = eah * x0 + b * integral;
  EXPECT_NEAR(s.Phi(0, 0) * x0 + s.Gamma0(0, 0) * w0 + s.Gamma1(0, 0) * (w1 - w0), exact, 1e-13);
}

TEST(ResetObserver, SampledFlowTracksPlantWithUnknownInput) {
  // With y sampled at 1 kHz from a plant driven by an unknown sine v, the FOH flow keeps
  // x̂ within 1e-5 of x once the initial error has decayed: the UI is decoupled (MD = 0).
  const ObserverConfig cfg = test::paperObserver();
  ResetObserver obs(cfg.cuio, cfg.plant.C);
  const double h = 1e-3;
  Vector x(3);
  x << -5, -5, 10;
  obs.initialize(Vector::Zero(3), cfg.plant.C * x);
  Matrix Bw(3, 2);
  Bw << cfg.plant.B, cfg.plant.D;
  CachedDiscretizer plant(cfg.plant.A, Bw);
  for (int k = 0; k < 15000; ++k) {
    const double t = k * h;
    Vector w0(2), w1(2);
    w0 << 0.5, std::sin(2 * t);
    w1 << 0.5, std::sin(2 * (t + h));
    const Vector y0 = cfg.plant.C * x;
    const DiscreteStep& s = plant.step(h);
    x = s.Phi * x + s.Gamma0 * w0 + s.Gamma1 * (w1 - w0);
    obs.flow(h, w0.head(1), y0, cfg.plant.C * x);
  }
  EXPECT_LT((obs.estimate(cfg.plant.C * x) - x).norm(), 1e-5);
}

TEST(Metrics, GramianOfLongSegmentsMatchesLyapunovLimit) {
  // W(h) → W∞ with NᵀW∞ + W∞N = -I as h → ∞; W(h) = W∞ - Φᵀ W∞ Φ for every h.
  const Matrix N = test::paperObserver().cuio.N;
  Eigen::Matrix<double, 9, 9> kron = Eigen::Matrix<double, 9, 9>::Zero();
  const Matrix I = Matrix::Identity(3, 3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) kron.block<3, 3>(3 * i, 3 * j) = N(j, i) * I + (i == j ? Matrix(N.transpose()) : Matrix::Zero(3, 3));
  Eigen::Matrix<double, 9, 1> rhs = -Eigen::Map<const Eigen::Matrix<double, 9, 1>>(I.data());
  const Eigen::Matrix<double, 9, 1> w = kron.fullPivLu().solve(rhs);
  const Matrix W_inf = Eigen::Map<const Matrix>(w.data(), 3, 3);
  ASSERT_LT((N.transpose() * W_inf + W_inf * N + I).norm(), 1e-10);
  for (double h : {0.01, 1.0, 7.0, 60.0}) {
    const Matrix Phi = (N * h).exp();
    EXPECT_LT((errorGramian(N, h) - (W_inf - Phi.transpose() * W_inf * Phi)).norm(), 1e-9 * (1 + W_inf.norm()))
        << "h = " << h;
  }
}
