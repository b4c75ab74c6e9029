// Monte Carlo comparison R-UIO vs C-UIO (Table performance-index-percent) on the paper's
// printed design, and its building blocks: bands, initial states, uncertain states,
// the monte_carlo: section, threads, ranking.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "paper_fixture.h"
#include "reset_uio/core/io/design_options_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/evaluation/monte_carlo.h"

using namespace reset_uio;

namespace {

double sum(const std::array<double, 5>& a) { return a[0] + a[1] + a[2] + a[3] + a[4]; }

const MonteCarloSummary& paperLaw1() {
  static const MonteCarloSummary s = [] {
    MonteCarloOptions o;  // 1000 trials, seed 1, law 1
    o.jobs = 2;
    return runMonteCarlo(test::paperObserver(), o);
  }();
  return s;
}

}  // namespace

TEST(MonteCarlo, Bands) {
  EXPECT_EQ(improvementBand(-35.0), 0);  // worse runs fall in the first band, as the paper's rows
  EXPECT_EQ(improvementBand(19.99), 0);
  EXPECT_EQ(improvementBand(20.0), 1);
  EXPECT_EQ(improvementBand(59.9), 2);
  EXPECT_EQ(improvementBand(79.99), 3);
  EXPECT_EQ(improvementBand(80.0), 4);
  EXPECT_EQ(improvementBand(100.0), 4);
}

TEST(MonteCarlo, UncertainStatesAreTheUnmeasuredOnes) {
  const Matrix C = test::rows({{1, 0, 0}, {0, 0, 1}});
  EXPECT_EQ(defaultUncertainStates(C), std::vector<int>({1}));  // the paper's x2
  const Matrix C2 = test::rows({{1, 1, 0}, {0, 0, 1}});
  EXPECT_EQ(defaultUncertainStates(C2), std::vector<int>({0, 1}));
}

TEST(MonteCarlo, InitialStatesAreSeededUniform) {
  MonteCarloOptions o;
  const Matrix a = monteCarloInitialStates(3, o), b = monteCarloInitialStates(3, o);
  EXPECT_EQ((a - b).norm(), 0.0);
  EXPECT_LE(a.maxCoeff(), 20.0);
  EXPECT_GE(a.minCoeff(), -20.0);
  EXPECT_NEAR(a.mean(), 0.0, 0.7);                        // σ of the mean: 11.5/√3000 = 0.21
  EXPECT_NEAR(a.array().square().mean(), 400.0 / 3.0, 8.0);  // E x² = 20²/3
  o.seed = 2;
  EXPECT_GT((monteCarloInitialStates(3, o) - a).norm(), 1.0);
}

// Table performance-index-percent, law 1: avg ‖e‖₂ improvement 21.33 %, T_s 24.03 %.
TEST(MonteCarlo, PaperDesignLaw1MatchesThePaper) {
  const MonteCarloSummary& s = paperLaw1();
  EXPECT_EQ(s.trials, 1000);
  EXPECT_NEAR(s.avg_l2_improvement, 21.33, 2.5);  // measured 23.14 (seed 1)
  EXPECT_NEAR(s.avg_ts_improvement, 24.03, 2.5);  // measured 25.60
  EXPECT_NEAR(s.avg_l2_improvement, 23.14, 0.05);
  EXPECT_NEAR(s.avg_ts_improvement, 25.60, 0.05);
  EXPECT_NEAR(sum(s.l2_bands), 100.0, 1e-9);
  EXPECT_NEAR(sum(s.ts_bands), 100.0, 1e-9);
  EXPECT_NEAR(s.l2_bands[0], 57.2, 3.0);  // measured 58.1
  EXPECT_NEAR(s.ts_bands[0] + s.ts_bands[1], 39.3 + 52.0, 2.0);  // measured 29.0 + 60.9
  EXPECT_GT(s.avg_resets, 0.5);
  EXPECT_LT(s.avg_l2_reset, s.avg_l2_baseline);
  EXPECT_GE(s.l2_improved_share, s.both_improved_share);
}

void expectSameMetrics(const RunMetrics& a, const RunMetrics& b, size_t i) {
  EXPECT_EQ(a.l2_norm, b.l2_norm) << i;
  EXPECT_EQ(a.settling_time, b.settling_time) << i;
  EXPECT_EQ(a.transient_l2, b.transient_l2) << i;
  EXPECT_EQ(a.steady_rms, b.steady_rms) << i;
}

// Every field of every trial, bit for bit, whether the trials run here or come back from
// worker processes as records (fork_pool.h); progress reaches the total in the calling thread.
void expectSameRuns(MonteCarloOptions o, int jobs) {
  std::vector<RunComparison> serial, parallel;
  o.jobs = 1;
  runMonteCarlo(test::paperObserver(), o, {}, &serial);
  o.jobs = jobs;
  int last = 0, calls = 0;
  runMonteCarlo(test::paperObserver(), o, [&](int done, int) { last = done; ++calls; }, &parallel);
  EXPECT_EQ(last, o.trials);
  EXPECT_EQ(calls, o.trials);  // once per trial
  ASSERT_EQ(serial.size(), parallel.size());
  for (size_t i = 0; i < serial.size(); ++i) {
    expectSameMetrics(serial[i].baseline, parallel[i].baseline, i);
    expectSameMetrics(serial[i].reset, parallel[i].reset, i);
    ASSERT_EQ(serial[i].kalman.has_value(), parallel[i].kalman.has_value()) << i;
    ASSERT_EQ(serial[i].gdm.has_value(), parallel[i].gdm.has_value()) << i;
    if (serial[i].kalman) expectSameMetrics(*serial[i].kalman, *parallel[i].kalman, i);
    if (serial[i].gdm) expectSameMetrics(*serial[i].gdm, *parallel[i].gdm, i);
    EXPECT_EQ(serial[i].l2_improvement, parallel[i].l2_improvement) << i;
    EXPECT_EQ(serial[i].ts_improvement, parallel[i].ts_improvement) << i;
    EXPECT_EQ(serial[i].resets, parallel[i].resets) << i;
  }
}

TEST(MonteCarlo, WorkerProcessesDoNotChangeResults) {
  MonteCarloOptions o;
  o.trials = 60;
  expectSameRuns(o, 2);
  expectSameRuns(o, 7);  // more processes than the trials divide evenly into
}

TEST(MonteCarlo, SampledRunsWithKalmanBaselinesComeBackWhole) {
  MonteCarloOptions o;
  o.trials = 5;
  o.t_end = 3.0;
  o.sampling.transient = 1.0;  // the steady RMS over (1, 3] s
  o.sampling.sample_rate = 100.0;
  o.sampling.noise_sigma = 0.05;
  o.sampling.kalman.mode = KalmanMode::kBoth;
  expectSameRuns(o, 3);
}

// A trial that throws in a worker is run again by the caller, whose error reaches the caller.
TEST(MonteCarlo, ATrialErrorReachesTheCaller) {
  MonteCarloOptions o;
  o.trials = 4;
  o.jobs = 2;
  o.make_u = [] {
    return SignalFn([](double) -> Vector { throw Error(ErrorKind::kInput, "u", "bad signal"); });
  };
  test::expectErrorNaming("bad signal", [&] { runMonteCarlo(test::paperObserver(), o); });
}

TEST(MonteCarlo, WithoutResetsNothingImproves) {
  MonteCarloOptions o;
  o.trials = 30;
  o.supervisor.enable_reset = false;
  const MonteCarloSummary s = runMonteCarlo(test::paperObserver(), o);
  EXPECT_NEAR(s.avg_l2_improvement, 0.0, 1e-9);
  EXPECT_NEAR(s.avg_ts_improvement, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.l2_bands[0], 100.0);
  EXPECT_DOUBLE_EQ(s.worse_share, 0.0);
  EXPECT_DOUBLE_EQ(s.avg_resets, 0.0);
  EXPECT_GT(s.avg_l2_baseline, 1.0);
}

TEST(MonteCarlo, SectionParsing) {
  const Matrix C = test::rows({{1, 0, 0}, {0, 0, 1}});
  const MonteCarloOptions d = parseMonteCarloSection(YAML::Load("A: 1"), C);
  EXPECT_EQ(d.trials, 1000);
  EXPECT_DOUBLE_EQ(d.half_width, 5.0);
  const MonteCarloOptions o = parseMonteCarloSection(
      YAML::Load("monte_carlo: {trials: 50, seed: 9, half_width: 2, uncertain: [1, 2],\n"
                 "  initial_state_box: {lower: [-1, -2, -3], upper: [1, 2, 3]}}"),
      C);
  EXPECT_EQ(o.trials, 50);
  EXPECT_EQ(o.seed, 9u);
  EXPECT_EQ(o.uncertain, std::vector<int>({0, 1}));
  EXPECT_DOUBLE_EQ(o.box_upper(2), 3.0);
  auto fieldOf = [&](const char* text) {
    try {
      parseMonteCarloSection(YAML::Load(text), C);
    } catch (const Error& e) {
      return e.field();
    }
    return std::string("no error");
  };
  EXPECT_EQ(fieldOf("monte_carlo: {trials: 0}"), "monte_carlo/trials");
  EXPECT_EQ(fieldOf("monte_carlo: {uncertain: [4]}"), "monte_carlo/uncertain");
  EXPECT_EQ(fieldOf("monte_carlo: {half_width: .nan}"), "monte_carlo/half_width");
  EXPECT_EQ(fieldOf("monte_carlo: {initial_state_box: {lower: [0, 0], upper: [1, 1]}}"),
            "monte_carlo/initial_state_box/lower");
}

TEST(MonteCarlo, RankingCriteria) {
  MonteCarloSummary a, b;
  a.both_improved_share = 60;
  a.avg_l2_improvement = 10;
  b.both_improved_share = 60;
  b.avg_l2_improvement = 12;
  EXPECT_TRUE(ranksBetter(b, a, RankCriterion::kBoth));  // tie broken by the average
  EXPECT_FALSE(ranksBetter(a, b, RankCriterion::kBoth));
  a.avg_ts_improvement = 30;
  EXPECT_TRUE(ranksBetter(a, b, RankCriterion::kAvgTs));
  EXPECT_EQ(rankCriterionFromString("avg_l2"), RankCriterion::kAvgL2);
  EXPECT_THROW(rankCriterionFromString("best"), Error);
}
