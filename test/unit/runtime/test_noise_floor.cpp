// Noise-aware reset supervision: the reset floor max_i V_i > V_floor, V_floor = κ trace(P Σ)
// with N Σ + Σ Nᵀ + σ² L Lᵀ = 0, and the time regularisation t ≥ t_last_reset + T_min,
// on the paper's example (x(0) = (-5, -5, 10), x2 ∈ [-5, 5], x̂(0) = 0).
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>

#include "paper_fixture.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/io/estimator_options_io.h"
#include "reset_uio/core/runtime/noise_floor.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/simulation/sampled_plant.h"
#include "reset_uio/core/simulation/simulator.h"

namespace reset_uio {
namespace {

using test::paperOptions;

const Vector kX0 = (Vector(3) << -5, -5, 10).finished();

SimulationOptions paperSimulation(int law, double t_end = 20.0) {
  SimulationOptions o;
  o.x0 = kX0;
  o.box_lower = paperOptions().box_lower;
  o.box_upper = paperOptions().box_upper;
  o.supervisor.law = resetLawFromInt(law);
  o.t_end = t_end;
  o.dt = 0.01;
  o.record = false;
  return o;
}

struct NoisyRun {
  std::vector<EstimatorStep> steps;
  std::vector<double> max_V;        // max_i V_i after each sample
  std::vector<ResetRecord> resets;
  int suppressed = 0;               // sum of step.suppressed_by_floor
};

// The paper plant at 100 Hz, u = sin t, v = 0.5 sin 2t + 0.2, white noise of std σ on
// both outputs (seeded), through a SampledEstimator.
NoisyRun runNoisy(SampledEstimator& est, double sigma, double t_end, unsigned long seed = 7) {
  const double rate = 100.0;
  SampledPlant plant(est.config().plant, 1.0 / rate, kX0, sigma, seed);
  NoisyRun run;
  Vector u_prev;
  for (long k = 0; k <= static_cast<long>(t_end * rate + 0.5); ++k) {
    const double t = k / rate;
    const Vector u = Vector::Constant(1, std::sin(t));
    const Vector v = Vector::Constant(1, 0.5 * std::sin(2.0 * t) + 0.2);
    const EstimatorStep step = est.process(Sample{t, u_prev, plant.output()});
    run.steps.push_back(step);
    run.max_V.push_back(est.supervisor().lyapunov().maxCoeff());
    run.resets.insert(run.resets.end(), step.resets.begin(), step.resets.end());
    run.suppressed += step.suppressed_by_floor;
    plant.step(u, v);
    u_prev = u;
  }
  return run;
}

using test::expectErrorNaming;

// Σ by the Kronecker form (I ⊗ N + N ⊗ I) vec Σ = -vec(σ² L Lᵀ), independent of SLICOT.
Matrix kroneckerCovariance(const Matrix& N, const Matrix& L, double sigma) {
  const long n = N.rows();
  const Matrix I = Matrix::Identity(n, n);
  Matrix K = Matrix::Zero(n * n, n * n);
  for (long i = 0; i < n; ++i)
    for (long j = 0; j < n; ++j) {
      K.block(i * n, j * n, n, n) += I(i, j) * N;  // I ⊗ N
      K.block(i * n, j * n, n, n) += N(i, j) * I;  // N ⊗ I
    }
  const Matrix Q = sigma * sigma * L * L.transpose();
  const Vector vec_sigma = K.fullPivLu().solve(-Eigen::Map<const Vector>(Q.data(), n * n));
  return Eigen::Map<const Matrix>(vec_sigma.data(), n, n);
}

TEST(ResetFloor, WithoutNoiseTheAutoFloorIsZeroAndThePaperResetsAreUnchanged) {
  const ObserverConfig config = test::paperObserver();
  EXPECT_EQ(autoResetFloor(config, 0.0, kDefaultResetFloorKappa), 0.0);
  // The reset instants of law 1 as `ruio_design simulate` printed them before the floor and
  // the interval existed (commit 5bf37ee, --x0=-5,-5,10, box x2 ∈ [-5, 5], 20 s).
  const double before[] = {0.23541949843236626, 3.1348455545693366, 6.02830202659766,
                           8.921758510957023,   11.815214995322478, 14.70867147977337,
                           17.602127964132887};
  SimulationOptions o = paperSimulation(1);
  o.supervisor.v_floor = 0.0;
  o.supervisor.min_reset_interval = 0.0;
  const SimulationResult r = simulate(config, o);
  ASSERT_EQ(r.resets.size(), 7u);
  for (size_t k = 0; k < r.resets.size(); ++k) EXPECT_EQ(r.resets[k].t, before[k]) << "reset " << k + 1;
  EXPECT_EQ(r.reset.l2_norm, 5.192639353311029);
  EXPECT_EQ(r.baseline.l2_norm, 8.195665174122308);

  // Sampled: σ = 0 with the auto floor, and the floor set to 0, give the very same run as
  // options that never mention the floor; the noise-free run keeps resetting.
  EstimatorOptions declared = paperOptions();
  declared.noise_sigma = 0.0;
  declared.reset_floor = std::nullopt;  // auto
  EstimatorOptions zero = paperOptions();
  zero.reset_floor = 0.0;
  SampledEstimator plain(config, paperOptions()), with_auto(config, declared), with_zero(config, zero);
  EXPECT_EQ(with_auto.resetFloor(), 0.0);
  const NoisyRun a = runNoisy(plain, 0.0, 20.0), b = runNoisy(with_auto, 0.0, 20.0),
                 c = runNoisy(with_zero, 0.0, 20.0);
  ASSERT_GE(a.resets.size(), 5u);
  ASSERT_EQ(a.resets.size(), b.resets.size());
  ASSERT_EQ(a.resets.size(), c.resets.size());
  for (size_t k = 0; k < a.resets.size(); ++k) {
    EXPECT_EQ(a.resets[k].t, b.resets[k].t);
    EXPECT_EQ(a.resets[k].t, c.resets[k].t);
  }
  EXPECT_EQ(plain.estimate(), with_auto.estimate());
  EXPECT_EQ(b.suppressed, 0);
  EXPECT_EQ(with_auto.suppressedByFloor(), 0);
}

TEST(ResetFloor, AutoFloorIsKappaTracePSigmaWithSigmaSolvingTheLyapunovEquation) {
  const ObserverConfig config = test::paperObserver();
  const Matrix& N = config.cuio.N;
  const Matrix& L = config.cuio.L;
  for (double sigma : {0.01, 0.05, 0.2}) {
    const Matrix Sigma = stationaryErrorCovariance(N, L, sigma);
    const Matrix Q = sigma * sigma * L * L.transpose();
    const Matrix residual = N * Sigma + Sigma * N.transpose() + Q;  // N Σ + Σ Nᵀ + σ² L Lᵀ
    EXPECT_LT(residual.norm(), 1e-10 * (Q.norm() + 2 * N.norm() * Sigma.norm())) << "sigma " << sigma;
    EXPECT_LT((Sigma - Sigma.transpose()).norm(), 1e-12 * Sigma.norm());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix>(Sigma).eigenvalues().minCoeff(), -1e-12 * Sigma.norm());
    const Matrix independent = kroneckerCovariance(N, L, sigma);
    EXPECT_LT((Sigma - independent).norm(), 1e-9 * independent.norm()) << "sigma " << sigma;
    for (double kappa : {0.5, 1.0, 3.0}) {
      const double expected = kappa * (config.reset.P * independent).trace();
      EXPECT_NEAR(autoResetFloor(config, sigma, kappa), expected, 1e-9 * expected);
    }
    // trace(P Σ) scales with σ²
    EXPECT_NEAR(autoResetFloor(config, sigma, 1.0) / autoResetFloor(config, 0.01, 1.0),
                sigma * sigma / 1e-4, 1e-9 * sigma * sigma / 1e-4);
  }
  EstimatorOptions o = paperOptions();
  o.noise_sigma = 0.05;
  o.reset_floor_kappa = 2.0;
  EXPECT_NEAR(SampledEstimator(config, o).resetFloor(), autoResetFloor(config, 0.05, 2.0), 1e-15);
  o.reset_floor = 0.125;  // a number overrides auto
  SampledEstimator est(config, o);
  EXPECT_EQ(est.resetFloor(), 0.125);
  SupervisorOptions law2 = est.options().supervisor;
  law2.law = ResetLaw::kSum;
  law2.v_floor = 7.0;  // the floor belongs to setNoiseOptions: kept
  est.setSupervisorOptions(law2);
  EXPECT_EQ(est.resetFloor(), 0.125);
  EXPECT_EQ(est.supervisor().options().v_floor, 0.125);
  est.setNoiseOptions(0.05, std::nullopt, 1.0);
  EXPECT_NEAR(est.resetFloor(), autoResetFloor(config, 0.05, 1.0), 1e-15);
  EXPECT_EQ(est.options().supervisor.law, ResetLaw::kSum);
}

// Validate-then-commit: κ and σ each in range but κ trace(P Σ) overflowing to inf. Before,
// setNoiseOptions committed the options before the supervisor refused the floor: the floor
// read inf and every later change (and reinitialize) was refused. Now the derived floor is
// checked first, the refusal names it, and the estimator is exactly as before: a twin that
// never got the request runs bit-identically afterwards, and later changes still apply.
TEST(ResetFloor, AnOverflowingDerivedFloorIsRefusedBeforeAnythingChanges) {
  const ObserverConfig config = test::paperObserver();
  SampledEstimator est(config, paperOptions()), twin(config, paperOptions());  // σ = 0: floor 0
  est.setNoiseOptions(0.0, std::nullopt, 1e300);  // accepted: κ · 0 = 0
  twin.setNoiseOptions(0.0, std::nullopt, 1e300);
  SampledPlant plant(config.plant, 0.01, (Vector(3) << -5, -5, 10).finished(), 0.05, 7);
  Vector u_prev;
  const auto step = [&](long k) {
    const Vector y = plant.output();
    const EstimatorStep a = est.process(Sample{k * 0.01, u_prev, y}), b = twin.process(Sample{k * 0.01, u_prev, y});
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(est.estimate(), twin.estimate()) << "k = " << k;
    EXPECT_TRUE(est.estimate().allFinite());
    u_prev = Vector::Constant(1, std::sin(k * 0.01));
    plant.step(u_prev, Vector::Constant(1, 0.2));
  };
  for (long k = 0; k < 100; ++k) step(k);
  const EstimatorOptions before = est.options();
  try {
    est.setNoiseOptions(1e5, std::nullopt, 1e300);  // the sequence: σ = 1e5 after κ = 1e300
    ADD_FAILURE() << "an infinite auto floor was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "reset_floor");
    EXPECT_NE(std::string(e.what()).find("inf"), std::string::npos) << e.what();  // says which value
    EXPECT_NE(std::string(e.what()).find("reset_floor_kappa"), std::string::npos) << e.what();
  }
  EXPECT_EQ(est.resetFloor(), 0.0);
  EXPECT_EQ(est.supervisor().options().v_floor, 0.0);
  EXPECT_EQ(est.options().noise_sigma, before.noise_sigma);
  EXPECT_EQ(est.options().reset_floor_kappa, 1e300);
  for (long k = 100; k < 200; ++k) step(k);  // the same run as the twin's
  // σ = 1 then κ = 1e308: refused the same way; every later valid change and reinitialize apply.
  est.setNoiseOptions(1.0, std::nullopt, 1.0);
  expectErrorNaming("reset_floor", [&] { est.setNoiseOptions(1.0, std::nullopt, 1e308); });
  EXPECT_NEAR(est.resetFloor(), autoResetFloor(config, 1.0, 1.0), 1e-12);
  est.setNoiseOptions(0.0, std::nullopt, 1.0);
  EXPECT_EQ(est.resetFloor(), 0.0);
  est.reinitialize();
  EXPECT_EQ(est.process(Sample{2.0, u_prev, plant.output()}).status, SampleStatus::kInitialized);
  EXPECT_TRUE(est.estimate().allFinite());
  // The start-up path refuses the same values (it always did): the same check.
  EstimatorOptions o = paperOptions();
  o.noise_sigma = 1e5;
  o.reset_floor_kappa = 1e300;
  expectErrorNaming("reset_floor", [&] { SampledEstimator refused(config, o); });
  // With auto, κ trace(P Σ₁) per unit σ̂² must be finite, else σ̂ would overflow it later.
  o = paperOptions();
  o.noise_sigma_auto = true;
  o.reset_floor_kappa = 1e308;
  ASSERT_FALSE(std::isfinite(1e308 * autoResetFloor(config, 1.0, 1.0)));
  expectErrorNaming("reset_floor", [&] { SampledEstimator refused(config, o); });
}

// One change is one commit: a request that turns noise_sigma_auto off and sets an overflowing
// floor is refused whole, and the running σ̂ is still there (before, auto was switched off, and
// the estimate lost, before the floor was refused).
TEST(ResetFloor, ARefusedChangeKeepsTheRunningNoiseEstimate) {
  const ObserverConfig config = test::paperObserver();
  EstimatorOptions o = paperOptions();
  o.noise_sigma_auto = true;
  SampledEstimator est(config, o);
  SampledPlant plant(config.plant, 0.01, (Vector(3) << -5, -5, 10).finished(), 0.05, 3);
  Vector u_prev;
  for (long k = 0; k <= 2000; ++k) {
    est.process(Sample{k * 0.01, u_prev, plant.output()});
    u_prev = Vector::Constant(1, std::sin(k * 0.01));
    plant.step(u_prev, Vector::Constant(1, 0.2));
  }
  ASSERT_TRUE(est.noiseSigmaEstimateValid());
  const double sigma_hat = est.noiseSigmaEstimate(), floor = est.resetFloor();
  EstimatorOptions next = est.options();
  next.noise_sigma_auto = false;
  next.noise_sigma = 1e5;
  next.reset_floor_kappa = 1e300;
  next.supervisor.epsilon = 0.02;
  expectErrorNaming("reset_floor", [&] { est.setOptions(next); });
  ASSERT_NE(est.noiseEstimator(), nullptr);
  EXPECT_EQ(est.noiseSigmaEstimate(), sigma_hat);
  EXPECT_EQ(est.resetFloor(), floor);
  EXPECT_TRUE(est.options().noise_sigma_auto);
  EXPECT_EQ(est.options().supervisor.epsilon, paperOptions().supervisor.epsilon);
  EXPECT_EQ(est.supervisor().options().epsilon, paperOptions().supervisor.epsilon);
}

TEST(ResetFloor, WithNoiseResetsBelowTheFloorAreSuppressedAndCounted) {
  const ObserverConfig config = test::paperObserver();
  const double sigma = 0.05;
  EstimatorOptions o = paperOptions();
  o.noise_sigma = sigma;
  SampledEstimator floored(config, o);
  const double floor = floored.resetFloor();
  ASSERT_GT(floor, 0.0);
  const NoisyRun run = runNoisy(floored, sigma, 60.0);
  o.reset_floor = 0.0;  // the paper's rule on the same noisy samples
  SampledEstimator paper(config, o);
  const NoisyRun without = runNoisy(paper, sigma, 60.0);

  ASSERT_GE(run.resets.size(), 1u) << "the transient still resets";
  EXPECT_LT(run.resets.size(), without.resets.size());
  for (const ResetRecord& r : run.resets)  // no reset with max_i V_i ≤ V_floor
    EXPECT_GT(r.V_before.maxCoeff(), floor) << "reset at t = " << r.t;
  EXPECT_GE(run.suppressed, 1);
  EXPECT_EQ(run.suppressed, floored.suppressedByFloor());
  for (size_t k = 0; k < run.steps.size(); ++k) {
    const EstimatorStep& s = run.steps[k];
    if (s.decision.suppressed_by_floor) {
      EXPECT_LE(run.max_V[k], floor) << "sample " << k;  // blocked only below the floor
      EXPECT_TRUE(s.resets.empty());
    }
  }
  // The resets before the vertices fall below the floor are the paper's own: same instants.
  size_t same = 0;
  while (same < run.resets.size() && same < without.resets.size() &&
         std::abs(run.resets[same].t - without.resets[same].t) < 1e-9)
    ++same;
  EXPECT_EQ(same, run.resets.size());
  // Without the floor nothing is suppressed.
  EXPECT_EQ(without.suppressed, 0);
  EXPECT_EQ(paper.resetFloor(), 0.0);
}

TEST(MinResetInterval, ConsecutiveResetsAreAtLeastTheIntervalApartAndLocatedAtItsEnd) {
  const ObserverConfig config = test::paperObserver();
  // Law 3 chatters (a reset every ~2 ms after t ≈ 1.8 s): the interval decides its pace.
  const SimulationResult free_run = simulate(config, paperSimulation(3, 10.0));
  SimulationOptions o = paperSimulation(3, 10.0);
  o.supervisor.min_reset_interval = 0.5;
  const SimulationResult r = simulate(config, o);
  ASSERT_GE(r.resets.size(), 5u);
  EXPECT_LT(r.resets.size(), free_run.resets.size() / 10);
  EXPECT_EQ(r.resets[0].t, free_run.resets[0].t);  // the first reset is not delayed
  int at_the_end = 0;
  for (size_t k = 1; k < r.resets.size(); ++k) {
    const double gap = r.resets[k].t - r.resets[k - 1].t;
    EXPECT_GE(gap, 0.5 - 1e-9) << "reset " << k + 1;
    if (gap < 0.5 + 1e-8) ++at_the_end;  // the first allowed instant, located in the step
  }
  EXPECT_GE(at_the_end, static_cast<int>(r.resets.size()) / 2);

  // The sampled estimator: the same rule, to the located instant.
  EstimatorOptions eo = paperOptions();
  eo.supervisor.law = ResetLaw::kMaxNormDecay;
  eo.supervisor.min_reset_interval = 0.5;
  SampledEstimator est(config, eo);
  const NoisyRun run = runNoisy(est, 0.0, 10.0);
  ASSERT_GE(run.resets.size(), 5u);
  for (size_t k = 1; k < run.resets.size(); ++k)
    EXPECT_GE(run.resets[k].t - run.resets[k - 1].t, 0.5 - 1e-9) << "reset " << k + 1;
  ASSERT_EQ(run.resets.size(), r.resets.size());
  for (size_t k = 0; k < r.resets.size(); ++k)  // sampled and exact agree on the instants
    EXPECT_NEAR(run.resets[k].t, r.resets[k].t, 1e-4) << "reset " << k + 1;

  // 0 is the paper's rule: identical to a run that never sets it.
  SimulationOptions zero = paperSimulation(3, 10.0);
  zero.supervisor.min_reset_interval = 0.0;
  const SimulationResult z = simulate(config, zero);
  ASSERT_EQ(z.resets.size(), free_run.resets.size());
  for (size_t k = 0; k < z.resets.size(); ++k) EXPECT_EQ(z.resets[k].t, free_run.resets[k].t);
}

TEST(ResetFloor, ReplayJsonReportsTheFloorAndTheSuppressedResets) {
  const ObserverConfig config = test::paperObserver();
  const std::string dir = "/tmp/ruio_noise_floor_" + std::to_string(getpid());
  ASSERT_EQ(mkdir(dir.c_str(), 0700), 0);
  const std::string samples = dir + "/samples.csv";
  test::writeNoisySamples(samples, config, 0.05, 3);
  const std::string common = "replay " + test::sourcePath("config/paper_example_observer.yaml") +
                             " --samples=" + samples + " --box-lower=-5,-5,10 --box-upper=-5,5,10 --json";
  const test::ToolRun floored = test::runDesignTool(common + " --noise-sigma=0.05", dir);
  const test::ToolRun paper = test::runDesignTool(common + " --noise-sigma=0.05 --reset-floor=0", dir);
  const test::ToolRun spaced = test::runDesignTool(common + " --min-reset-interval=5", dir);
  const test::ToolRun bad = test::runDesignTool(common + " --reset-floor=-1", dir);
  std::remove(samples.c_str());
  rmdir(dir.c_str());
  ASSERT_EQ(floored.code, 0) << floored.err;
  ASSERT_EQ(paper.code, 0) << paper.err;
  ASSERT_EQ(spaced.code, 0) << spaced.err;
  const auto f = nlohmann::json::parse(floored.out), p = nlohmann::json::parse(paper.out),
             sp = nlohmann::json::parse(spaced.out);
  const double floor = f["reset_floor"].get<double>();
  EXPECT_NEAR(floor, autoResetFloor(config, 0.05, kDefaultResetFloorKappa), 1e-12 * floor);
  EXPECT_EQ(f["noise_sigma"].get<double>(), 0.05);
  EXPECT_GE(f["suppressed_by_floor"].get<int>(), 1);
  EXPECT_LT(f["reset_count"].get<int>(), p["reset_count"].get<int>());
  for (const auto& r : f["resets"]) {
    double max_V = 0.0;
    for (const auto& v : r["V_before"]) max_V = std::max(max_V, v.get<double>());
    EXPECT_GT(max_V, floor) << "reset at t = " << r["t"];
  }
  EXPECT_EQ(p["reset_floor"].get<double>(), 0.0);
  EXPECT_EQ(p["suppressed_by_floor"].get<int>(), 0);
  EXPECT_EQ(sp["min_reset_interval"].get<double>(), 5.0);
  ASSERT_GE(sp["resets"].size(), 2u);  // law 1 alone resets every ~2.9 s
  for (size_t k = 1; k < sp["resets"].size(); ++k)
    EXPECT_GE(sp["resets"][k]["t"].get<double>() - sp["resets"][k - 1]["t"].get<double>(), 5.0 - 1e-9);
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.err.find("reset_floor"), std::string::npos) << bad.err;
}

TEST(NoiseOptions, BadValuesAreErrorsNamingTheOption) {
  const ObserverConfig config = test::paperObserver();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto with = [&](auto change) {
    EstimatorOptions o = paperOptions();
    change(o);
    return [config, o] { SampledEstimator est(config, o); };
  };
  expectErrorNaming("noise_sigma", with([](EstimatorOptions& o) { o.noise_sigma = -0.1; }));
  expectErrorNaming("noise_sigma", with([&](EstimatorOptions& o) { o.noise_sigma = nan; }));
  expectErrorNaming("reset_floor", with([](EstimatorOptions& o) { o.reset_floor = -1.0; }));
  expectErrorNaming("reset_floor", with([&](EstimatorOptions& o) { o.reset_floor = nan; }));
  expectErrorNaming("reset_floor_kappa", with([](EstimatorOptions& o) { o.reset_floor_kappa = 0.0; }));
  expectErrorNaming("reset_floor_kappa", with([](EstimatorOptions& o) { o.reset_floor_kappa = -2.0; }));
  expectErrorNaming("min_reset_interval",
                    with([](EstimatorOptions& o) { o.supervisor.min_reset_interval = -0.5; }));
  expectErrorNaming("min_reset_interval",
                    with([&](EstimatorOptions& o) { o.supervisor.min_reset_interval = nan; }));
  expectErrorNaming("noise_sigma", [&] { autoResetFloor(config, -1.0, 1.0); });
  expectErrorNaming("reset_floor_kappa", [&] { autoResetFloor(config, 0.1, 0.0); });
  SampledEstimator est(config, paperOptions());
  expectErrorNaming("reset_floor", [&] { est.setNoiseOptions(0.05, -3.0, 1.0); });
  EXPECT_EQ(est.resetFloor(), 0.0);  // a refused change leaves the options as they were
  SupervisorOptions s;
  s.v_floor = -1.0;
  expectErrorNaming("reset_floor", [&] { s.validate(); });

  // From YAML (the node's params and replay --params): the key path is named.
  const std::string box = "initial_state_box: {lower: [-5, -5, 10], upper: [-5, 5, 10]}";
  const auto parse = [&](const std::string& extra) {
    return parseEstimatorOptions(YAML::Load("{" + box + ", " + extra + "}"), 3, "~");
  };
  const EstimatorOptions good = parse("noise_sigma: 0.05, reset_floor: auto, reset_floor_kappa: 2, min_reset_interval: 0.25");
  EXPECT_EQ(good.noise_sigma, 0.05);
  EXPECT_FALSE(good.reset_floor.has_value());
  EXPECT_EQ(good.reset_floor_kappa, 2.0);
  EXPECT_EQ(good.supervisor.min_reset_interval, 0.25);
  EXPECT_EQ(parse("reset_floor: 0.3").reset_floor.value_or(-1.0), 0.3);
  EXPECT_FALSE(parse("reset_floor: 0.3, reset_floor_auto: true").reset_floor.has_value());
  EXPECT_FALSE(parseEstimatorOptions(YAML::Load("{" + box + "}"), 3, "~").reset_floor.has_value());
  expectErrorNaming("noise_sigma", [&] { parse("noise_sigma: -1"); });
  expectErrorNaming("noise_sigma", [&] { parse("noise_sigma: .nan"); });
  expectErrorNaming("reset_floor", [&] { parse("reset_floor: -0.5"); });
  expectErrorNaming("reset_floor", [&] { parse("reset_floor: often"); });
  expectErrorNaming("reset_floor", [&] { parse("reset_floor_auto: false"); });
  expectErrorNaming("reset_floor_kappa", [&] { parse("reset_floor_kappa: 0"); });
  expectErrorNaming("min_reset_interval", [&] { parse("min_reset_interval: -1"); });
}

}  // namespace
}  // namespace reset_uio
