// SampledEstimator: the per-sample R-UIO the ROS node and `ruio_design replay` run,
// on the paper's example (Section Simulation): x(0) = (-5, -5, 10), x2 ∈ [-5, 5].
#include <gtest/gtest.h>

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "paper_fixture.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/io/estimator_options_io.h"
#include "reset_uio/core/input/held_input.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/simulation/sampled_plant.h"
#include "reset_uio/core/io/signal_io.h"
#include "reset_uio/core/simulation/signal_generator.h"
#include "reset_uio/core/simulation/simulator.h"
#include "reset_uio/core/design/uio_design.h"

namespace reset_uio {
namespace {

using test::paperOptions;
using test::rows;

// The paper's plant, its K (LQR, Q = R = I) and Y, and the chosen P, F, A_R
// (λ_f = 1.1, λ_j = 0.8, τ_j = 1), to the paper's 4 decimals.
ObserverConfig paperConfig() {
  ObserverConfig c;
  c.plant.A = rows({{-1, 1, 0}, {-1, 0, 0}, {0, -1, -1}});
  c.plant.B = rows({{0}, {0}, {1}});
  c.plant.C = rows({{1, 0, 0}, {0, 0, 1}});
  c.plant.D = rows({{-1}, {0}, {0}});
  const Matrix Y = Matrix::Ones(3, 2);
  const Matrix K = rows({{1.2926, 0.3638}, {-0.7654, -1.0076}, {0.3638, 0.9830}});
  c.cuio = cuioFromGain(c.plant, Y, uioE(c.plant, Y), K);
  c.reset.F = rows({{-0.4090, 0.2892, 0.4246}, {0.2892, 0.7555, 0.7758}, {0.4246, 0.7758, 0.9560}});
  c.reset.P = rows({{1.1029, -0.1262, -0.3658}, {-0.1262, 1.1057, 0.1314}, {-0.3658, 0.1314, 0.6295}});
  c.reset.A_R = rows({{-0.0009, 1.0, 0.0}, {0.1295, 0.3264, 0.0}, {-0.0031, 2.0019, 0.0}});
  c.reset.lambda_f = 1.1;
  c.reset.lambda_j = 0.8;
  c.reset.tau_j = 1.0;
  c.H = jumpMatrixH(c.reset.A_R, c.cuio.M);
  return c;
}


const Vector kX0 = (Vector(3) << -5, -5, 10).finished();

struct PaperRun {
  std::vector<EstimatorStep> steps;
  double max_error_after_8s = 0.0, l2_reset = 0.0, l2_baseline = 0.0;
};

// The plant at `rate` Hz with u = sin t and v = 2 sin(3t) (never seen by the observer).
PaperRun runPaper(SampledEstimator& est, double t_end, double rate = 100.0) {
  SampledPlant plant(paperConfig().plant, 1.0 / rate, kX0);
  PaperRun run;
  Vector u_prev;
  for (long k = 0; k * (1.0 / rate) <= t_end + 1e-9; ++k) {
    const double t = k / rate;
    const Vector u = Vector::Constant(1, std::sin(t)), v = Vector::Constant(1, 2.0 * std::sin(3.0 * t));
    Sample s{t, u_prev, plant.output()};
    run.steps.push_back(est.process(s));
    const double e = (est.estimate() - plant.state()).norm();
    const double e_base = (est.baselineEstimate() - plant.state()).norm();
    if (k > 0) {  // ‖e‖₂² by the rectangle rule
      run.l2_reset += e * e / rate;
      run.l2_baseline += e_base * e_base / rate;
    }
    if (t >= 8.0) run.max_error_after_8s = std::max(run.max_error_after_8s, e);
    plant.step(u, v);
    u_prev = u;
  }
  run.l2_reset = std::sqrt(run.l2_reset);
  run.l2_baseline = std::sqrt(run.l2_baseline);
  return run;
}

TEST(SampledEstimator, FirstSampleStartsAtXHat0WithBoxVertices) {
  SampledEstimator est(paperConfig(), paperOptions());
  EXPECT_FALSE(est.initialized());
  const EstimatorStep step = est.process({2.0, Vector(), (Vector(2) << -5, 10).finished()});
  EXPECT_EQ(step.status, SampleStatus::kInitialized);
  EXPECT_TRUE(est.initialized());
  EXPECT_NEAR(est.estimate().norm(), 0.0, 1e-12);  // x̂(0) = 0
  ASSERT_EQ(est.supervisor().vertices().cols(), 2);  // x2 ∈ [-5, 5]: two corners
  // e_vi(0) = x̂(0) - v_i = (5, ∓5, -10)
  const Matrix& V = est.supervisor().vertices();
  EXPECT_NEAR(V.col(0)(0), 5.0, 1e-12);
  EXPECT_NEAR(std::abs(V.col(0)(1)), 5.0, 1e-12);
  EXPECT_NEAR(V.col(0)(1), -V.col(1)(1), 1e-12);
  EXPECT_NEAR(V.col(1)(2), -10.0, 1e-12);
  EXPECT_EQ(est.supervisor().resetCount(), 0);
  EXPECT_NEAR(est.timeSinceStart(), 0.0, 1e-12);
}

TEST(SampledEstimator, BaselineErrorFollowsNExactlyEnough) {
  // e' = N e for the C-UIO: after 2 s at 1 kHz, e(2) = e^{2N} e(0) to the FOH error of y.
  EstimatorOptions o = paperOptions();
  o.supervisor.enable_reset = false;
  SampledEstimator est(paperConfig(), o);
  const PaperRun run = runPaper(est, 2.0, 1000.0);
  SampledPlant plant(paperConfig().plant, 1e-3, kX0);
  for (int k = 0; k < 2000; ++k)
    plant.step(Vector::Constant(1, std::sin(k * 1e-3)), Vector::Constant(1, 2.0 * std::sin(3e-3 * k)));
  const Vector e_expected = (paperConfig().cuio.N * 2.0).exp() * (-kX0);  // e(0) = x̂(0) - x(0)
  EXPECT_NEAR((est.baselineEstimate() - plant.state() - e_expected).norm(), 0.0, 1e-4);
  EXPECT_NEAR((est.estimate() - est.baselineEstimate()).norm(), 0.0, 1e-12);  // no reset: same
  EXPECT_EQ(est.supervisor().resetCount(), 0);
}

TEST(SampledEstimator, PaperExampleResetsLowerEveryVertexAndBeatTheBaseline) {
  SampledEstimator est(paperConfig(), paperOptions());
  const PaperRun run = runPaper(est, 12.0);
  int resets = 0;
  for (const auto& step : run.steps)
    for (const ResetRecord& r : step.resets) {
      ++resets;
      EXPECT_EQ(r.index, resets);
      ASSERT_EQ(r.V_before.size(), 2);
      for (int i = 0; i < 2; ++i) {
        EXPECT_LT(r.V_after(i), r.V_before(i));                              // λ_j < 1 in the sector
        EXPECT_LE(r.V_before(i), (1 - 0.005) * r.V_tau(i) + 1e-6);          // (lyap-trm2), located
      }
    }
  EXPECT_GE(resets, 1);
  EXPECT_EQ(est.supervisor().resetCount(), resets);
  EXPECT_LT(run.max_error_after_8s, 0.05);
  EXPECT_LT(run.l2_reset, run.l2_baseline);
  EXPECT_GT(run.l2_baseline, 7.0);   // the paper's C-UIO ‖e‖₂ = 8.19 over 20 s
  EXPECT_LT(run.l2_baseline, 8.5);
}

TEST(SampledEstimator, ResetInstantsMatchTheExactSimulator) {
  SampledEstimator est(paperConfig(), paperOptions());
  const PaperRun run = runPaper(est, 10.0);
  std::vector<double> times;
  for (const auto& step : run.steps)
    for (const ResetRecord& r : step.resets) times.push_back(r.t);
  SimulationOptions sim;
  sim.x0 = kX0;
  sim.x_hat0 = Vector::Zero(3);
  sim.box_lower = paperOptions().box_lower;
  sim.box_upper = paperOptions().box_upper;
  sim.t_end = 10.0;
  sim.dt = 0.01;
  sim.record = false;
  const SimulationResult exact = simulate(paperConfig(), sim);
  ASSERT_GE(times.size(), 1u);
  ASSERT_EQ(times.size(), exact.resets.size());
  for (size_t k = 0; k < times.size(); ++k)  // both locate the instant inside the step
    EXPECT_NEAR(times[k], exact.resets[k].t, 1e-6) << "reset " << k + 1;
}

TEST(SampledEstimator, RejectsBadSamplesAndKeepsItsState) {
  SampledEstimator est(paperConfig(), paperOptions());
  const Vector y = (Vector(2) << -5, 10).finished(), u = Vector::Zero(1);
  EXPECT_EQ(est.process({0.0, u, Vector::Zero(3)}).reason, RejectReason::kOutputSize);
  EXPECT_FALSE(est.initialized());
  est.process({0.0, u, y});
  est.process({0.01, u, y});
  const Vector x_hat = est.estimate();
  Vector y_nan = y;
  y_nan(1) = NAN;
  EXPECT_EQ(est.process({0.02, u, y_nan}).reason, RejectReason::kOutputNonFinite);
  EXPECT_EQ(est.process({0.02, Vector::Constant(1, INFINITY), y}).reason, RejectReason::kInputNonFinite);
  EXPECT_EQ(est.process({0.02, Vector::Zero(2), y}).reason, RejectReason::kInputSize);
  EXPECT_EQ(est.process({0.02, Vector(), y}).reason, RejectReason::kInputMissing);  // B ≠ 0
  EXPECT_EQ(est.process({0.005, u, y}).reason, RejectReason::kStampNotIncreasing);
  EXPECT_EQ(est.process({0.01, u, y}).reason, RejectReason::kStampNotIncreasing);
  EXPECT_EQ(est.process({NAN, u, y}).reason, RejectReason::kStampNonFinite);
  EXPECT_EQ(est.process({0.02, u, y}).status, SampleStatus::kFlowed);
  EXPECT_TRUE(est.estimate().allFinite());
  EXPECT_GT((est.estimate() - x_hat).norm(), 0.0);  // the good sample moved it
  EXPECT_NEAR(est.lastTime(), 0.02, 1e-15);
}

TEST(SampledEstimator, GapLongerThanMaxGapRestartsAtTheSample) {
  EstimatorOptions o = paperOptions();
  o.max_gap = 0.5;
  SampledEstimator est(paperConfig(), o);
  const Vector y = (Vector(2) << -5, 10).finished(), u = Vector::Zero(1);
  est.process({0.0, u, y});
  est.process({0.4, u, y});
  EXPECT_GT(est.timeSinceStart(), 0.39);
  const EstimatorStep step = est.process({1.0, u, y});
  EXPECT_EQ(step.status, SampleStatus::kInitialized);
  EXPECT_EQ(step.reason, RejectReason::kGap);
  EXPECT_NEAR(est.timeSinceStart(), 0.0, 1e-12);
  EXPECT_NEAR(est.estimate().norm(), 0.0, 1e-12);
}

TEST(SampledEstimator, ReinitializeRestartsVerticesAndResetCount) {
  SampledEstimator est(paperConfig(), paperOptions());
  runPaper(est, 6.0);
  ASSERT_GE(est.supervisor().resetCount(), 1);
  EXPECT_THROW(est.reinitialize(Vector::Zero(2)), Error);  // wrong size: refused, unchanged
  const Vector lower = (Vector(3) << -5, -6, 10).finished(), upper = (Vector(3) << -5, 6, 10).finished();
  est.reinitialize(Vector::Ones(3), lower, upper);
  const EstimatorStep step = est.process({7.0, Vector::Zero(1), (Vector(2) << 0, 0).finished()});
  EXPECT_EQ(step.status, SampleStatus::kInitialized);
  EXPECT_EQ(est.supervisor().resetCount(), 0);
  EXPECT_NEAR((est.estimate() - Vector::Ones(3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(est.supervisor().vertices().col(0)(1) + est.supervisor().vertices().col(1)(1), 2.0, 1e-12);  // 1 ∓ 6
}

TEST(SampledEstimator, ChangedLawTakesEffectAtTheNextSample) {
  SampledEstimator est(paperConfig(), paperOptions());
  SupervisorOptions o = est.options().supervisor;
  o.law = ResetLaw::kSum;
  est.setSupervisorOptions(o);
  EXPECT_EQ(est.supervisor().options().law, ResetLaw::kSum);
  o.epsilon = 2.0;
  EXPECT_THROW(est.setSupervisorOptions(o), Error);
  EXPECT_EQ(est.options().supervisor.epsilon, 0.005);
}

TEST(SampledEstimator, OptionsFromYamlNameTheBadKey) {
  const YAML::Node good = YAML::Load(
      "{x_hat0: [0, 0, 0], initial_state_box: {lower: [-5, -5, 10], upper: [-5, 5, 10]},"
      " reset_law: 2, epsilon: 0.01, rearm_on_fresh_entry: true}");
  const EstimatorOptions o = parseEstimatorOptions(good, 3, "~");
  EXPECT_EQ(o.supervisor.law, ResetLaw::kSum);
  EXPECT_DOUBLE_EQ(o.supervisor.epsilon, 0.01);
  EXPECT_EQ(o.supervisor.rearm, TauRearm::kFreshEntry);
  try {
    parseEstimatorOptions(YAML::Load("{initial_state_box: {lower: [1, 2], upper: [1, 2, 3]}}"), 3, "~");
    FAIL() << "a 2-entry box must be refused";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("initial_state_box"), std::string::npos) << err.what();
  }
  try {
    parseEstimatorOptions(YAML::Load("{reset_law: 7, initial_state_box: {lower: [0,0,0], upper: [0,0,0]}}"), 3, "~");
    FAIL() << "law 7 must be refused";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("reset_law"), std::string::npos) << err.what();
  }
}

TEST(HeldInput, PicksTheInputInForceAtTheStartOfTheInterval) {
  HeldInput held(1.0);
  EXPECT_FALSE(held.heldOver(0.0, 0.01).has_value());
  EXPECT_TRUE(held.push(0.0, Vector::Constant(1, 0.0)));
  EXPECT_TRUE(held.push(0.01, Vector::Constant(1, 1.0)));
  EXPECT_TRUE(held.push(0.02, Vector::Constant(1, 2.0)));
  EXPECT_DOUBLE_EQ(held.heldOver(0.01, 0.02)->coeff(0), 1.0);   // u(t_{k-1}), not u(t_k)
  EXPECT_DOUBLE_EQ(held.heldOver(0.015, 0.02)->coeff(0), 1.0);
  EXPECT_DOUBLE_EQ(held.heldOver(-0.5, 0.005)->coeff(0), 0.0);  // u starts inside the interval
  EXPECT_FALSE(held.heldOver(-0.5, -0.1).has_value());
  EXPECT_TRUE(held.push(2.0, Vector::Constant(1, 3.0)));        // drops entries older than 1 s
  EXPECT_EQ(held.size(), 1u);
  EXPECT_DOUBLE_EQ(held.heldOver(1.5, 2.0)->coeff(0), 3.0);
}

// The u history bound: u stamps that do not advance were all kept (RSS 18.5 -> 51.9 MB after
// 600 000 of them); now they are refused (counted by the caller) and the count is bounded.
TEST(HeldInput, RefusesStampsThatDoNotAdvanceAndBoundsTheCount) {
  HeldInput held(5.0, 100);
  ASSERT_TRUE(held.push(1.0, Vector::Constant(1, 7.0)));
  int refused = 0;
  for (int k = 0; k < 600000; ++k) refused += !held.push(1.0, Vector::Constant(1, k));  // duplicates
  EXPECT_EQ(refused, 600000);
  EXPECT_EQ(held.size(), 1u);
  EXPECT_DOUBLE_EQ(held.heldOver(1.0, 1.1)->coeff(0), 7.0);  // the first u at t = 1 s stays
  EXPECT_FALSE(held.push(0.5, Vector::Constant(1, 0.0)));     // older: refused as well
  EXPECT_FALSE(held.push(std::nan(""), Vector::Constant(1, 0.0)));
  // Advancing stamps 1 µs apart: all inside the 5 s window, so only the count trims them.
  for (int k = 1; k <= 1000; ++k) ASSERT_TRUE(held.push(1.0 + 1e-6 * k, Vector::Constant(1, k)));
  EXPECT_EQ(held.size(), 100u);
  EXPECT_DOUBLE_EQ(held.heldOver(1.0 + 1e-6 * 950, 2.0)->coeff(0), 950.0);
  // The oldest kept is k = 901: an interval starting before it gets that u (u began inside).
  EXPECT_DOUBLE_EQ(held.heldOver(1.0, 2.0)->coeff(0), 901.0);
  EXPECT_EQ(HeldInput().size(), 0u);
  EXPECT_EQ(toString(RejectReason::kInputStampNotIncreasing), std::string("input_stamp_not_increasing"));
}

TEST(SignalGenerator, SineStepAndSeededRandomWalk) {
  auto sine = parseSignalGenerator(YAML::Load("{type: sine, amplitude: 2, frequency: 0.5, phase: 0.1}"), "v", 1);
  EXPECT_NEAR(sine.at(0.3)(0), 2.0 * std::sin(2 * M_PI * 0.5 * 0.3 + 0.1), 1e-14);
  auto step = parseSignalGenerator(YAML::Load("{type: step, initial: [0, 1], final: [2, 3], time: 1.5}"), "u", 2);
  EXPECT_DOUBLE_EQ(step.at(1.4)(1), 1.0);
  EXPECT_DOUBLE_EQ(step.at(1.5)(0), 2.0);
  const YAML::Node walk = YAML::Load("{type: random_walk, sigma: 0.5, seed: 7}");
  auto a = parseSignalGenerator(walk, "u", 1), b = parseSignalGenerator(walk, "u", 1);
  double last = 0.0;
  for (int k = 1; k <= 100; ++k) {
    last = a.at(0.01 * k)(0);
    EXPECT_DOUBLE_EQ(last, b.at(0.01 * k)(0));
  }
  EXPECT_NE(last, 0.0);
  EXPECT_THROW(parseSignalGenerator(YAML::Load("{type: triangle}"), "u", 1), Error);
  EXPECT_THROW(parseSignalGenerator(YAML::Load("{type: constant, value: [1, 2]}"), "u", 1), Error);
}

// offset ± amplitude with the sign of the sine of the same keys, + at its upward zeros.
TEST(SignalGenerator, SquareIsTheSignOfItsSine) {
  const YAML::Node spec = YAML::Load("{type: square, amplitude: [3, 1], frequency: [0.5, 2], phase: [0, 1], offset: [0.2, -1]}");
  auto square = parseSignalGenerator(spec, "v", 2);
  EXPECT_EQ(square.type(), SignalGenerator::Type::kSquare);
  for (double t = 0.0; t < 4.0; t += 0.0137) {
    const Vector w = square.at(t);
    const double s0 = std::sin(2 * M_PI * 0.5 * t), s1 = std::sin(2 * M_PI * 2 * t + 1);
    if (std::abs(s0) > 1e-9) {
      EXPECT_DOUBLE_EQ(w(0), 0.2 + (s0 > 0 ? 3.0 : -3.0)) << t;
    }
    if (std::abs(s1) > 1e-9) {
      EXPECT_DOUBLE_EQ(w(1), -1 + (s1 > 0 ? 1.0 : -1.0)) << t;
    }
  }
  EXPECT_DOUBLE_EQ(square.at(0.0)(0), 3.2);   // the upward zero of sin at t = 0
  EXPECT_DOUBLE_EQ(square.at(1.0)(0), -2.8);  // half a period (1 s at 0.5 Hz): the downward zero
  EXPECT_DOUBLE_EQ(square.at(2.0)(0), 3.2);   // a full period
  // Defaults as the sine's: amplitude 1, frequency 1 Hz, phase 0, offset 0.
  auto unit = parseSignalGenerator(YAML::Load("{type: square}"), "v", 1);
  EXPECT_DOUBLE_EQ(unit.at(0.25)(0), 1.0);
  EXPECT_DOUBLE_EQ(unit.at(0.75)(0), -1.0);
  EXPECT_THROW(parseSignalGenerator(YAML::Load("{type: square, amplitude: [1, 2, 3]}"), "v", 2), Error);
}

TEST(SampledPlant, ExactStepMatchesTheMatrixExponential) {
  const ObserverConfig c = paperConfig();
  SampledPlant plant(c.plant, 0.1, kX0);
  plant.step(Vector::Zero(1), Vector::Zero(1));
  EXPECT_NEAR((plant.state() - (c.plant.A * 0.1).exp() * kX0).norm(), 0.0, 1e-12);
  EXPECT_NEAR((plant.output() - c.plant.C * plant.state()).norm(), 0.0, 1e-15);
  // constant u = 1 from x = 0: x(h) = A⁻¹ (e^{Ah} - I) B
  SampledPlant forced(c.plant, 0.1, Vector::Zero(3));
  forced.step(Vector::Ones(1), Vector::Zero(1));
  const Matrix expected = c.plant.A.inverse() * ((c.plant.A * 0.1).exp() - Matrix::Identity(3, 3)) * c.plant.B;
  EXPECT_NEAR((forced.state() - expected).norm(), 0.0, 1e-12);
  EXPECT_THROW(SampledPlant(c.plant, 0.0, kX0), Error);
}

}  // namespace
}  // namespace reset_uio
