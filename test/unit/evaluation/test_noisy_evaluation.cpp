// Noise and sampling in the offline tools: simulateSampled() (the node's path: SampledPlant
// → SampledEstimator) against the exact simulate(), the noisy Monte Carlo's seed, and the
// refusal of bad options / flags, on the paper's example (x(0) = (-5, -5, 10), x2 ∈ [-5, 5]).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "paper_fixture.h"
#include "reset_uio/core/io/design_options_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/evaluation/monte_carlo.h"
#include "reset_uio/core/simulation/sampled_simulation.h"
#include "reset_uio/core/simulation/simulator.h"

namespace reset_uio {
namespace {

SimulationOptions paperRun(int law, bool record = false) {
  SimulationOptions o;
  o.x0 = (Vector(3) << -5, -5, 10).finished();
  o.box_lower = test::paperOptions().box_lower;
  o.box_upper = test::paperOptions().box_upper;
  o.supervisor.law = resetLawFromInt(law);
  o.t_end = 20.0;
  o.dt = 0.01;
  o.record = record;
  return o;
}

SamplingOptions at(double rate, double sigma = 0.0, std::uint64_t seed = 1) {
  SamplingOptions s;
  s.sample_rate = rate;
  s.noise_sigma = sigma;
  s.noise_seed = seed;
  return s;
}

using test::expectErrorNaming;

// Σ_j |Δ‖e‖²| over the resets of a recorded exact run (the two rows with the same t).
double jumpSum(const Trajectory& tr) {
  double sum = 0.0;
  for (size_t i = 0; i + 1 < tr.t.size(); ++i)
    if (tr.t[i + 1] == tr.t[i]) sum += std::abs(tr.e[i + 1].squaredNorm() - tr.e[i].squaredNorm());
  return sum;
}

TEST(SampledSimulation, NoiseFreeAgreesWithTheExactSimulation) {
  const ObserverConfig config = test::paperObserver();
  const SimulationResult exact = simulate(config, paperRun(1, true));
  ASSERT_EQ(exact.resets.size(), 7u);
  const Matrix& N = config.cuio.N;
  const double n2 = N.operatorNorm() * N.operatorNorm(), jumps = jumpSum(exact.trajectory);
  ASSERT_GT(jumps, 0.0);
  for (double rate : {100.0, 400.0}) {
    const double h = 1.0 / rate;
    const SimulationResult s = simulateSampled(config, paperRun(1), at(rate));
    ASSERT_EQ(s.resets.size(), exact.resets.size()) << rate << " Hz";
    for (size_t k = 0; k < s.resets.size(); ++k)
      EXPECT_NEAR(s.resets[k].t, exact.resets[k].t, h) << "reset " << k + 1;  // located inside a step
    // Tolerance on ‖e‖₂ = sqrt(∫‖e‖²): the trapezoid rule misses a jump of ‖e‖² inside a
    // step by at most h/2 |Δ‖e‖²| (jumps: Σ over the exact run's resets); on the flow,
    // f = ‖e‖², |f''| ≤ 4‖N‖² f, so its error is ≤ h²/12 · 4‖N‖² ∫f; y linear between
    // samples (the estimator's flow) is another O(h²), taken as large again. d√a = da / (2√a).
    const double l2 = exact.reset.l2_norm;
    const double tol = (0.5 * h * jumps + 2.0 * h * h / 3.0 * n2 * l2 * l2) / (2.0 * l2);
    EXPECT_NEAR(s.reset.l2_norm, l2, tol) << rate << " Hz";
    const double lb = exact.baseline.l2_norm;  // no jumps
    EXPECT_NEAR(s.baseline.l2_norm, lb, (2.0 * h * h / 3.0 * n2 * lb * lb) / (2.0 * lb)) << rate << " Hz";
  }
}

TEST(SampledSimulation, TransientAndSteadyIndicesSplitTheRunAtT) {
  const ObserverConfig config = test::paperObserver();
  SimulationOptions o = paperRun(1, true);
  SamplingOptions s = at(100.0, 0.05, 3);
  s.transient = 5.0;
  const SimulationResult r = simulateSampled(config, o, s);
  // Independently from the recorded samples (one per t_k, noise included in x̂).
  const Trajectory& tr = r.trajectory;
  ASSERT_EQ(tr.t.size(), 2001u);
  double transient = 0.0, steady = 0.0, total = 0.0;
  int count = 0;
  for (size_t k = 1; k < tr.t.size(); ++k) {
    const double area = 0.005 * (tr.e[k - 1].squaredNorm() + tr.e[k].squaredNorm());
    total += area;
    if (k <= 500) transient += area;
  }
  for (size_t k = 501; k < tr.t.size(); ++k, ++count) steady += tr.e[k].squaredNorm();
  EXPECT_NEAR(r.reset.transient_l2, std::sqrt(transient), 1e-12);
  EXPECT_NEAR(r.reset.l2_norm, std::sqrt(total), 1e-12);
  EXPECT_NEAR(r.reset.steady_rms, std::sqrt(steady / count), 1e-12);
  EXPECT_GT(r.reset.steady_rms, 0.0);  // noise keeps ‖e‖ off zero
}

TEST(SampledSimulation, ZeroSigmaAddsNoNoise) {
  const ObserverConfig config = test::paperObserver();
  const SimulationResult a = simulateSampled(config, paperRun(1, true), at(100.0, 0.0, 1));
  const SimulationResult b = simulateSampled(config, paperRun(1, true), at(100.0, 0.0, 99));
  EXPECT_EQ(a.reset.l2_norm, b.reset.l2_norm);  // the seed is not used
  ASSERT_EQ(a.resets.size(), b.resets.size());
  // ... and the estimate is the noise-free observer's: the C-UIO's error follows e' = N e
  // exactly between samples only if y is exact; its steady RMS decays to ~0.
  EXPECT_LT(a.baseline.steady_rms, 1e-2);
  const SimulationResult noisy = simulateSampled(config, paperRun(1), at(100.0, 0.05, 1));
  EXPECT_GT(noisy.baseline.steady_rms, 10.0 * a.baseline.steady_rms);
}

TEST(SampledSimulation, TheAutoFloorAppliesWithTheDeclaredNoiseAndCanBeTurnedOff) {
  const ObserverConfig config = test::paperObserver();
  SamplingOptions s = at(100.0, 0.05, 7);
  const SimulationResult with_auto = simulateSampled(config, paperRun(1), s);
  s.reset_floor = 0.0;
  const SimulationResult off = simulateSampled(config, paperRun(1), s);
  // Noise-free the run has 7 resets; with σ = 0.05 the floor (κ trace(P Σ) ≈ 0.0107,
  // doc/noise.md) stops the late ones, without it the noise keeps resetting.
  EXPECT_LT(with_auto.resets.size(), off.resets.size());
  EXPECT_LE(with_auto.resets.size(), 3u);
  EXPECT_LE(with_auto.reset.steady_rms, off.reset.steady_rms);
}

TEST(SampledSimulation, TheUnknownInputMovesThePlantButNotTheError) {
  // (UIO-Cond): e' = N e whatever v, so v changes x but the error only through y's
  // linear interpolation between samples (O(h²)); u enters both plant and observer.
  const ObserverConfig config = test::paperObserver();
  SimulationOptions with_v = paperRun(1, true);
  with_v.v = [](double t) { return Vector::Constant(1, 0.5 * std::sin(4.0 * M_PI * t) + 0.2); };
  const SimulationResult a = simulateSampled(config, paperRun(1, true), at(100.0));
  const SimulationResult b = simulateSampled(config, with_v, at(100.0));
  EXPECT_GT((a.trajectory.x.back() - b.trajectory.x.back()).norm(), 0.1);
  EXPECT_NEAR(a.reset.l2_norm, b.reset.l2_norm, 1e-6);
  EXPECT_EQ(a.resets.size(), b.resets.size());
}

TEST(NoisyMonteCarlo, IsReproducibleFromItsSeed) {
  const ObserverConfig config = test::paperObserver();
  MonteCarloOptions o;
  o.trials = 6;
  o.jobs = 2;
  o.sampling = at(100.0, 0.05, 11);
  std::vector<RunComparison> r1, r2, r3;
  const MonteCarloSummary a = runMonteCarlo(config, o, {}, &r1);
  const MonteCarloSummary b = runMonteCarlo(config, o, {}, &r2);
  o.sampling.noise_seed = 12;
  const MonteCarloSummary c = runMonteCarlo(config, o, {}, &r3);
  EXPECT_TRUE(a.sampled);
  EXPECT_EQ(a.avg_l2_reset, b.avg_l2_reset);
  EXPECT_EQ(a.avg_steady_rms_reset, b.avg_steady_rms_reset);
  EXPECT_EQ(a.avg_transient_l2_baseline, b.avg_transient_l2_baseline);
  for (size_t k = 0; k < r1.size(); ++k) EXPECT_EQ(r1[k].reset.l2_norm, r2[k].reset.l2_norm);
  EXPECT_NE(a.avg_steady_rms_reset, c.avg_steady_rms_reset);
  EXPECT_NE(a.avg_steady_rms_baseline, c.avg_steady_rms_baseline);
  // The averages are the runs' means.
  double mean = 0.0;
  for (const auto& run : r1) mean += run.baseline.steady_rms / 6.0;
  EXPECT_NEAR(a.avg_steady_rms_baseline, mean, 1e-12);
}

TEST(SamplingOptions, BadValuesNameTheOption) {
  expectErrorNaming("noise_sigma", [] { at(100.0, -0.1).validate(); });
  expectErrorNaming("noise_sigma", [] { at(0.0, 0.1).validate(); });  // no samples to add noise to
  expectErrorNaming("sample_rate", [] { at(std::nan("")).validate(); });
  expectErrorNaming("sample_rate", [] { at(-1.0).validate(); });
  expectErrorNaming("sample_rate", [] {
    simulateSampled(test::paperObserver(), paperRun(1), at(0.0));
  });
  SamplingOptions t = at(100.0);
  t.transient = 0.0;
  expectErrorNaming("transient", [&] { t.validate(); });
  MonteCarloOptions short_run;  // steady RMS over (transient, t_end] would be empty: NaN
  short_run.sampling = at(100.0);
  short_run.t_end = short_run.sampling.transient;
  expectErrorNaming("monte_carlo/t_end", [&] { short_run.validate(3); });
  short_run.t_end = short_run.sampling.transient + 0.5;
  EXPECT_NO_THROW(short_run.validate(3));
  short_run.sampling = at(0.0);  // continuous: no steady window, any t_end
  short_run.t_end = 1.0;
  EXPECT_NO_THROW(short_run.validate(3));
  SamplingOptions floor = at(100.0);
  floor.reset_floor = -1.0;
  expectErrorNaming("reset_floor", [&] { floor.validate(); });
  floor = at(0.0);
  floor.reset_floor = 0.0;  // a floor needs the sampled path
  expectErrorNaming("reset_floor", [&] { floor.validate(); });
  expectErrorNaming("sample_rate", [] { parseSamplingKeys(YAML::Load("{sample_rate: 0}")); });
  expectErrorNaming("noise_sigma", [] { parseSamplingKeys(YAML::Load("{sample_rate: 50, noise_sigma: -1}")); });
  const SamplingOptions keys = parseSamplingKeys(YAML::Load("{sample_rate: 50, noise_sigma: 0.02}"));
  EXPECT_EQ(keys.sample_rate, 50.0);
  EXPECT_EQ(keys.noise_sigma, 0.02);
  EXPECT_FALSE(parseSamplingKeys(YAML::Load("{A: 1}")).sampled());
}

TEST(SamplingFlags, BadFlagsExitWithCode2NamingTheFlag) {
  const std::string dir = ::testing::TempDir();
  const std::string sim = "simulate " + test::sourcePath("config/paper_example_observer.yaml") +
                          " --x0=-5,-5,10 --box-lower=-5,-5,10 --box-upper=-5,5,10 --t-end=2 --json ";
  const struct { const char* args; const char* flag; } cases[] = {
      {"--sample-rate=100 --noise-sigma=-0.1", "--noise-sigma"},
      {"--noise-sigma=0.1", "--noise-sigma"},
      {"--sample-rate=0", "--sample-rate"},
      {"--sample-rate=nan", "--sample-rate"},
      {"--sample-rate=-5", "--sample-rate"},
      {"--sample-rate=100 --v=sine:1", "--v"},
      {"--sample-rate=100 --v=square:1", "--v"},  // square needs AMPLITUDE,FREQUENCY as sine
      {"--sample-rate=100 --v=triangle:1,2", "--v"},
      {"--v=sine", "--v"},
      {"--sample-rate=100 --transient=-1", "--transient"},
  };
  for (const auto& c : cases) {
    const test::ToolRun r = test::runDesignTool(sim + c.args, dir);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.flag), std::string::npos) << c.args << ": " << r.err;
  }
  const test::ToolRun bad_eval = test::runDesignTool(
      "evaluate " + test::sourcePath("config/paper_example_observer.yaml") +
          " --trials=2 --quiet --noise-sigma=0.1",
      dir);
  EXPECT_EQ(bad_eval.code, 2) << bad_eval.err;
  EXPECT_NE(bad_eval.err.find("--noise-sigma"), std::string::npos) << bad_eval.err;
  // A good sampled run: the appended keys are there.
  const test::ToolRun ok = test::runDesignTool(sim + "--sample-rate=100 --noise-sigma=0.01 --v=sine:0.5,2,0,0.2", dir);
  ASSERT_EQ(ok.code, 0) << ok.err;
  const auto j = nlohmann::json::parse(ok.out);
  EXPECT_TRUE(j["reset"].contains("transient_l2"));
  EXPECT_TRUE(j["baseline"].contains("steady_rms"));
  EXPECT_EQ(j["sampling"]["sample_rate"], 100.0);
}

}  // namespace
}  // namespace reset_uio
