// Ceres-optimised C-UIO gain: J₀ = trace(X W₀) and trace Σ against independent
// computations (Van Loan Gramian + exact quadrature over the box), the adjoint gradient
// against finite differences, the Hurwitz guard, the paper example (Table tble-ISE set),
// the weight sweep, the noise-free gain directions, and a second plant (n=4, p=3, m=2).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include <unsupported/Eigen/MatrixFunctions>

#include "paper_fixture.h"
#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/design/gain_optimizer.h"
#include "reset_uio/core/numerics/metrics.h"
#include "reset_uio/core/design/uio_design.h"

namespace reset_uio {
namespace {

using test::rows;

// Table tble-ISE: x1 = -5, x3 = 10 known, x2 ∈ [-5, 5]; x̂(0) = 0.
const Vector kLower = (Vector(3) << -5, -5, 10).finished();
const Vector kUpper = (Vector(3) << -5, 5, 10).finished();

struct PaperSetup {
  PlantConfig plant = test::paperPlant();
  Matrix E = uioE(plant.sys, plant.Y);
  CuioDesign lqr = designCuio(plant.sys, plant.Y, GainSpec{});
  Matrix W0 = initialErrorMomentUniformBox(Vector::Zero(3), kLower, kUpper);
};

// ∫₀^T e^{Nᵀs} e^{Ns} ds as Σₖ (Φᵏ)ᵀ W(h) Φᵏ, Φ = e^{Nh}, W(h) by Van Loan over a short h
// (no Lyapunov solve). T = h·steps.
Matrix gramianBySteps(const Matrix& N, double h, int steps) {
  const Matrix Wh = errorGramian(N, h);
  const Matrix Phi = (N * h).exp();
  Matrix W = Matrix::Zero(N.rows(), N.cols()), Phik = Matrix::Identity(N.rows(), N.cols());
  for (int k = 0; k < steps; ++k) {
    W += Phik.transpose() * Wh * Phik;
    Phik = Phi * Phik;
  }
  return W;
}

Matrix centralDifference(const GainObjective& obj, const Matrix& K, double h) {
  Matrix g(K.rows(), K.cols());
  for (long i = 0; i < K.rows(); ++i)
    for (long j = 0; j < K.cols(); ++j) {
      Matrix Kp = K, Km = K;
      Kp(i, j) += h;
      Km(i, j) -= h;
      GainObjectiveValue vp, vm;
      EXPECT_TRUE(obj.evaluate(Kp, &vp, false));
      EXPECT_TRUE(obj.evaluate(Km, &vm, false));
      g(i, j) = (vp.J - vm.J) / (2.0 * h);
    }
  return g;
}

TEST(InitialErrorMoment, UniformBoxClosedFormAndVertices) {
  const Matrix W = initialErrorMomentUniformBox(Vector::Zero(3), kLower, kUpper);
  // e(0) = -x(0): mean (5, 0, -10), Var(e2) = 10²/12.
  EXPECT_LT((W - rows({{25, 0, -50}, {0, 100.0 / 12.0, 0}, {-50, 0, 100}})).norm(), 1e-12);
  // Midpoint quadrature of e eᵀ over x2 (independent of the closed form).
  Matrix Wq = Matrix::Zero(3, 3);
  const int steps = 20000;
  for (int k = 0; k < steps; ++k) {
    const double x2 = -5.0 + 10.0 * (k + 0.5) / steps;
    const Vector e = -(Vector(3) << -5, x2, 10).finished();
    Wq += e * e.transpose() / steps;
  }
  EXPECT_LT((W - Wq).norm(), 1e-6);
  // Two corners e = (5, ±5, -10), equal weights.
  const Matrix Wv = initialErrorMoment(Vector::Zero(3), kLower, kUpper, true);
  EXPECT_LT((Wv - rows({{25, 0, -50}, {0, 25, 0}, {-50, 0, 100}})).norm(), 1e-12);
  EXPECT_THROW(initialErrorMoment(Vector::Zero(3), Vector(), Vector(), false), Error);
  try {
    initialErrorMomentUniformBox(Vector::Zero(3), kUpper, kLower);
    FAIL();
  } catch (const Error& err) {
    EXPECT_EQ(err.field(), "initial_state_box/lower");
  }
}

TEST(GainObjective, J0AndTraceSigmaMatchIndependentComputations) {
  const PaperSetup s;
  const double sigma = 0.1;
  const GainObjective obj(s.plant.sys, s.E, s.W0, sigma, 1.0);
  GainObjectiveValue v;
  ASSERT_TRUE(obj.evaluate(s.lqr.K, &v));
  // ∫₀^∞ eᵀe for e(0) = -x(0), by Van Loan steps to T = 100 s (no Lyapunov solve; the tail
  // is below e^{-190}), averaged over x2 ∈ [-5, 5] with Simpson's rule (exact: quadratic).
  const Matrix W = gramianBySteps(s.lqr.N, 0.25, 400);
  auto energy = [&](double x2) {
    const Vector e = -(Vector(3) << -5, x2, 10).finished();
    return e.dot(W * e);
  };
  const double J0 = (energy(-5) + 4 * energy(0) + energy(5)) / 6.0;
  EXPECT_NEAR(v.J0, J0, 1e-8 * J0);
  // The paper's C-UIO ‖e‖₂ = 8.1944 is the corner x2 = -5 (x(0) = (-5, -5, 10)).
  EXPECT_NEAR(std::sqrt(energy(-5)), 8.1944, 2e-3);
  // trace Σ = σ² trace(Lᵀ W(∞) L), Σ = ∫ e^{Ns} σ²LLᵀ e^{Nᵀs} ds.
  EXPECT_NEAR(v.trace_sigma, sigma * sigma * (s.lqr.L.transpose() * W * s.lqr.L).trace(),
              1e-9 * v.trace_sigma);
  EXPECT_LT((v.L - s.lqr.L).norm(), 1e-12);  // L(K) agrees with designCuio's L
  EXPECT_NEAR(v.J, v.J0 + 1.0 * v.trace_sigma, 1e-12 * v.J);
}

TEST(GainObjective, AdjointGradientMatchesFiniteDifferences) {
  const PaperSetup s;
  const GainObjective obj(s.plant.sys, s.E, s.W0, 0.3, 2.0);
  std::srand(5);
  for (const Matrix& K : {Matrix(s.lqr.K), Matrix(s.lqr.K + 0.3 * Matrix::Random(3, 2))}) {
    GainObjectiveValue v;
    ASSERT_TRUE(obj.evaluate(K, &v));
    const Matrix fd = centralDifference(obj, K, 1e-6);
    EXPECT_LT((v.gradient - fd).norm(), 1e-6 * v.gradient.norm())
        << "adjoint\n" << v.gradient << "\nfinite differences\n" << fd;
  }
}

TEST(GainObjective, HurwitzGuardRejectsUnstableGain) {
  const PaperSetup s;
  const GainObjective obj(s.plant.sys, s.E, s.W0, 0.1, 1.0);
  GainObjectiveValue v;
  // K = 0: N = MA has the eigenvalue 0.3028 > 0.
  EXPECT_FALSE(obj.evaluate(Matrix::Zero(3, 2), &v));
  EXPECT_TRUE(std::isinf(v.J));
  EXPECT_GT(v.spectral_abscissa, 0.3);
  try {
    optimizeObserverGain(obj, Matrix::Zero(3, 2));
    FAIL();
  } catch (const Error& err) {
    EXPECT_EQ(err.kind(), ErrorKind::kNotHurwitz);
    EXPECT_EQ(err.field(), "K");
  }
}

TEST(GainOptimizer, HurwitzGuardKeepsIteratesStableFromNearTheBoundary) {
  const PaperSetup s;
  const GainObjective obj(s.plant.sys, s.E, s.W0, 0.1, 1.0);
  // Start at t·K_lqr with max Re λ(N) = -0.01 (bisection on t ∈ [0, 1]).
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 60; ++k) {
    const double t = 0.5 * (lo + hi);
    (spectralAbscissa(obj.N(t * s.lqr.K)) > -0.01 ? lo : hi) = t;
  }
  const Matrix K0 = hi * s.lqr.K;
  ASSERT_NEAR(spectralAbscissa(obj.N(K0)), -0.01, 1e-6);
  GainOptimizerOptions options;
  options.hold_noise_free_gain = false;
  const GainOptimization r = optimizeObserverGain(obj, K0, options);
  EXPECT_GT(r.rejected_evaluations, 0) << "the line search never tried a non-Hurwitz K";
  ASSERT_FALSE(r.iterate_abscissa.empty());
  for (double a : r.iterate_abscissa) EXPECT_LT(a, -options.hurwitz_margin);
  EXPECT_LT(r.optimum.spectral_abscissa, 0.0);
  EXPECT_LT(r.optimum.J, 0.5 * r.start.J);
}

TEST(GainOptimizer, PaperExampleLowersJ0WithinTheNoiseBound) {
  const PaperSetup s;
  const double sigma = 0.1, w = 1.0;
  const GainObjective obj(s.plant.sys, s.E, s.W0, sigma, w);
  const GainOptimization r = optimizeObserverGain(obj, s.lqr.K);
  EXPECT_TRUE(r.converged) << r.report;
  EXPECT_TRUE(r.bounded);
  EXPECT_NEAR(r.start.J0, 57.80, 0.01);  // LQR gain of the paper
  // Measured: J₀ 57.80 → 43.01 (-25.6 %), trace Σ 0.091 → 0.948.
  const double drop = 100.0 * (r.start.J0 - r.optimum.J0) / r.start.J0;
  EXPECT_GT(drop, 20.0);
  EXPECT_LT(r.optimum.J, r.start.J);
  // Documented bound: trace Σ(K*) ≤ trace Σ(K_lqr) + (J₀(K_lqr) - J₀(K*)) / w.
  EXPECT_LE(r.optimum.trace_sigma, r.start.trace_sigma + (r.start.J0 - r.optimum.J0) / w);
  EXPECT_LT(r.optimum.spectral_abscissa, 0.0);
  // Stationary: the gradient along the optimised directions vanishes.
  const Eigen::JacobiSVD<Matrix> svd(obj.S(), Eigen::ComputeFullU);
  const Matrix U = svd.matrixU().leftCols(numericalRank(obj.S()));
  EXPECT_LT((r.optimum.gradient * U).norm(), 1e-5 * r.start.gradient.norm());
  // The held (noise-free) component of K is the LQR one: (K* - K_lqr) b = 0, bᵀS = 0.
  const Vector b = svd.matrixU().col(1);
  EXPECT_LT((obj.S().transpose() * b).norm(), 1e-12);
  EXPECT_LT(((r.K - s.lqr.K) * b).norm(), 1e-9 * r.K.norm());
  // designCuio with method optimal gives the same gain.
  GainSpec spec;
  spec.method = GainSpec::Method::kOptimal;
  spec.noise_sigma = sigma;
  spec.weight = w;
  spec.initial_lower = kLower;
  spec.initial_upper = kUpper;
  const CuioDesign d = designCuio(s.plant.sys, s.plant.Y, spec);
  EXPECT_LT((d.K - r.K).norm(), 1e-9 * r.K.norm());
  spec.noise_sigma = 0.0;  // no minimiser: designCuio refuses instead of returning a huge K
  try {
    designCuio(s.plant.sys, s.plant.Y, spec);
    FAIL();
  } catch (const Error& err) {
    EXPECT_EQ(err.kind(), ErrorKind::kConfig);
    EXPECT_EQ(err.field(), "uio/gain/noise_sigma");
  }
}

TEST(GainOptimizer, NoiseFreeDirectionsLeaveLUnchanged) {
  // S CD = 0 (MD = 0), so bᵀS = 0 has a solution; K + a bᵀ gives the same L and Σ-input.
  const PaperSetup s;
  const GainObjective obj(s.plant.sys, s.E, s.W0, 0.1, 1.0);
  EXPECT_LT((obj.S() * s.plant.sys.C * s.plant.sys.D).norm(), 1e-12);
  const Vector b = (Vector(2) << 2, -1).finished();  // bᵀ S = 0 for S = [[0, 1], [0, 2]]
  EXPECT_LT((b.transpose() * obj.S()).norm(), 1e-12);
  const Vector a = (Vector(3) << 1, -2, 3).finished();
  EXPECT_LT((obj.L(s.lqr.K + a * b.transpose()) - obj.L(s.lqr.K)).norm(), 1e-12);
}

TEST(GainOptimizer, WeightSweepKeepsGainBoundedAndZeroWeightRunsOff) {
  const PaperSetup s;
  const double sigma = 0.1;
  double last_norm = std::numeric_limits<double>::infinity(), last_J0 = 0.0;
  double last_trace = std::numeric_limits<double>::infinity();
  // Measured ‖K*‖_F: w = 0.01 → 336, 0.1 → 105, 1 → 32.4, 10 → 9.46, 100 → 2.75.
  for (double w : {0.01, 0.1, 1.0, 10.0, 100.0}) {
    const GainObjective obj(s.plant.sys, s.E, s.W0, sigma, w);
    const GainOptimization r = optimizeObserverGain(obj, s.lqr.K);
    EXPECT_TRUE(r.converged) << "w = " << w << ": " << r.report;
    EXPECT_TRUE(r.bounded);
    EXPECT_LT(r.K.norm(), 1e3) << "w = " << w;
    EXPECT_LT(r.K.norm(), last_norm) << "w = " << w;            // more weight, smaller gain
    EXPECT_GT(r.optimum.J0, last_J0 - 1e-6) << "w = " << w;     // Pareto: J₀ up,
    EXPECT_LT(r.optimum.trace_sigma, last_trace + 1e-9) << "w = " << w;  // trace Σ down
    last_norm = r.K.norm();
    last_J0 = r.optimum.J0;
    last_trace = r.optimum.trace_sigma;
  }
  // Without the noise term nothing bounds K.
  const GainObjective noiseless(s.plant.sys, s.E, s.W0, 0.0, 1.0);
  const GainOptimization r0 = optimizeObserverGain(noiseless, s.lqr.K);
  EXPECT_FALSE(r0.bounded);
  EXPECT_GT(r0.K.norm(), 1e4);
  // Nor does it bound the noise-free directions when they are left free (any w).
  const GainObjective heavy(s.plant.sys, s.E, s.W0, sigma, 10.0);
  GainOptimizerOptions all;
  all.hold_noise_free_gain = false;
  const GainOptimization rf = optimizeObserverGain(heavy, s.lqr.K, all);
  EXPECT_FALSE(rf.bounded);
  EXPECT_EQ(rf.optimized_dimensions, 6);
  EXPECT_GT(rf.K.norm(), 1e4);
}

TEST(GainOptimizer, SecondPlantDifferentDimensions) {
  const PlantConfig plant = loadPlantConfig(test::sourcePath("config/second_plant.yaml"));
  ASSERT_EQ(plant.sys.n(), 4);
  ASSERT_EQ(plant.sys.p(), 3);
  ASSERT_EQ(plant.sys.m(), 2);
  ASSERT_EQ(plant.gain.method, GainSpec::Method::kOptimal);
  const Matrix E = uioE(plant.sys, plant.Y);
  const CuioDesign lqr = designCuio(plant.sys, plant.Y, GainSpec{});
  const Matrix W0 = initialErrorMoment(plant.gain.x_hat0, plant.gain.initial_lower,
                                       plant.gain.initial_upper, plant.gain.initial_vertices);
  // Uniform box: W₀ = diag((u - l)²/12) + m mᵀ, m = -(l + u)/2 = (0, -2, 0, 0).
  EXPECT_NEAR(W0(1, 1), 16.0 / 12.0 + 4.0, 1e-12);
  const GainObjective obj(plant.sys, E, W0, plant.gain.noise_sigma, plant.gain.weight);
  GainObjectiveValue v;
  ASSERT_TRUE(obj.evaluate(lqr.K, &v));
  EXPECT_LT((v.gradient - centralDifference(obj, lqr.K, 1e-6)).norm(), 1e-6 * v.gradient.norm());
  const GainOptimization r = optimizeObserverGain(obj, lqr.K);
  EXPECT_TRUE(r.converged) << r.report;
  EXPECT_EQ(r.optimized_dimensions, 4);  // n · rank(I + CE) = 4 · 1
  EXPECT_LT(r.optimum.J0, 0.8 * r.start.J0);  // measured 3.968 → 2.568
  EXPECT_LT(r.optimum.spectral_abscissa, 0.0);
  const CuioDesign d = designCuio(plant.sys, plant.Y, plant.gain);  // YAML: method optimal
  EXPECT_LT((d.K - r.K).norm(), 1e-9 * r.K.norm());
  EXPECT_TRUE(isHurwitz(d.N));
}

// One "optimal gain from the LQR start": designCuio's method optimal is optimalGainFromLqr
// from lqrCuio, to the bit (the design's candidates and `ruio_design gain` call the same).
TEST(GainOptimizer, OptimalGainFromTheLqrStartIsOne) {
  const PlantConfig plant = loadPlantConfig(test::sourcePath("config/second_plant.yaml"));
  const CuioDesign lqr = lqrCuio(plant.sys, plant.Y, plant.gain);
  const CuioDesign lqr_spec = designCuio(plant.sys, plant.Y, GainSpec{});  // Q, R: identity in the file
  EXPECT_EQ(lqr.K, lqr_spec.K);
  const Matrix W0 = initialErrorMoment(plant.gain.x_hat0, plant.gain.initial_lower,
                                       plant.gain.initial_upper, plant.gain.initial_vertices);
  const GainOptimization r = optimalGainFromLqr(plant.sys, lqr, W0, plant.gain.noise_sigma, plant.gain.weight);
  EXPECT_EQ(r.K_start, lqr.K);
  EXPECT_EQ(designCuio(plant.sys, plant.Y, plant.gain).K, r.K);  // YAML: method optimal
}

// The box of x(0) and x̂(0) of uio/gain are read for any method (`ruio_design gain` compares
// the LQR gain on them), and a malformed box is refused for any method too.
TEST(GainConfig, TheInitialBoxIsReadForAnyMethod) {
  YAML::Node root = YAML::LoadFile(test::sourcePath("config/second_plant.yaml"));
  root["uio"]["gain"]["method"] = "lqr";
  const PlantConfig plant = parsePlantConfig(root);
  EXPECT_EQ(plant.gain.method, GainSpec::Method::kLqr);
  ASSERT_EQ(plant.gain.initial_lower.size(), 4);
  EXPECT_EQ(plant.gain.initial_upper.size(), 4);
  root["uio"]["gain"]["initial_state_box"].remove("upper");
  test::expectErrorNaming("uio/gain/initial_state_box", [&] { parsePlantConfig(root); });
}

TEST(GainConfig, OptimalNeedsTheInitialBox) {
  YAML::Node root = YAML::LoadFile(test::sourcePath("config/second_plant.yaml"));
  root["uio"]["gain"]["initial_set"] = "corners";
  try {
    parsePlantConfig(root);
    FAIL();
  } catch (const Error& err) {
    EXPECT_EQ(err.field(), "uio/gain/initial_set");
  }
  root["uio"]["gain"]["initial_set"] = "vertices";
  EXPECT_TRUE(parsePlantConfig(root).gain.initial_vertices);
  root["uio"]["gain"].remove("initial_state_box");
  try {
    parsePlantConfig(root);
    FAIL();
  } catch (const Error& err) {
    EXPECT_EQ(err.kind(), ErrorKind::kConfig);
    EXPECT_EQ(err.field(), "uio/gain/initial_state_box");
  }
}

std::string runTool(const std::string& args, int* status) {
  const std::string cmd = std::string(RUIO_DESIGN_EXE) + " " + args + " 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t k = fread(buf, 1, sizeof buf, pipe)) out.append(buf, k);
  const int wait_status = pclose(pipe);
  *status = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;  // a signal is no exit code
  return out;
}

TEST(GainCommand, JsonReportsBothGainsAndTheImprovement) {
  int status = -1;
  const std::string out = runTool(
      "gain " + test::sourcePath("config/paper_example_plant.yaml") +
          " --box-lower=-5,-5,10 --box-upper=-5,5,10 --noise-sigma=0.1 --weight=1 --json",
      &status);
  ASSERT_EQ(status, 0) << out;
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_NEAR(j["lqr"]["J0"].get<double>(), 57.80, 0.01);
  EXPECT_GT(j["improvement_J0_percent"].get<double>(), 20.0);
  EXPECT_LE(j["optimal"]["trace_sigma"].get<double>(), j["trace_sigma_bound"].get<double>());
  EXPECT_EQ(j["optimal"]["K"].size(), 3u);
  EXPECT_EQ(j["optimal"]["eig_N"].size(), 3u);
  runTool("gain " + test::sourcePath("config/second_plant.yaml") + " --method=nope", &status);
  EXPECT_EQ(status, 2);
  runTool("gain " + test::sourcePath("config/paper_example_plant.yaml"), &status);
  EXPECT_EQ(status, 2);  // no initial box anywhere
}

}  // namespace
}  // namespace reset_uio
