// The estimator benchmark's runner (estimator_benchmark.h) on tiny cells: its C-UIO and
// R-UIO indices are those of simulateSampled() on the same trial, the cell is the mean of
// its trials, the trial's inputs are the Monte Carlo's, v̂'s error is the RMS the header
// defines, and bad options and files are refused naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "paper_fixture.h"
#include "reset_uio/core/evaluation/estimator_benchmark.h"
#include "reset_uio/core/baselines/kalman_baselines.h"
#include "reset_uio/core/simulation/signal_generator.h"
#include "reset_uio/core/io/benchmark_suite_io.h"
#include "reset_uio/core/io/signal_io.h"

namespace reset_uio {
namespace {

using test::expectErrorNaming;
using test::paperObserver;
using test::sourcePath;
using test::TempDir;
using test::write;

BenchmarkPlant tinyPaperPlant(InitialEstimate start = InitialEstimate::kGiven) {
  BenchmarkPlant p;
  p.name = "paper";
  p.x_hat0_mode = start;  // kGiven: the suite's x_hat0: zero
  p.observer = paperObserver();
  p.sample_rate = 100.0;
  p.t_end = 3.0;
  p.transient = 1.0;
  p.signals = {parseBenchmarkSignal("slow_sine", YAML::Load("{type: sine, amplitude: 0.5, frequency: 0.3, offset: 0.2}"),
                                    1, "plants/paper/signals/slow_sine"),
               parseBenchmarkSignal("walk", YAML::Load("{type: random_walk, sigma: 1, seed: 4}"), 1,
                                    "plants/paper/signals/walk")};
  return p;
}

BenchmarkOptions tinyOptions(int trials = 2) {
  BenchmarkOptions o;
  o.trials = trials;
  o.seed = 7;
  o.noise_sigmas = {0.0, 0.05};
  return o;
}

const EstimatorCellMetrics& column(const std::vector<EstimatorCellMetrics>& cols, const std::string& name) {
  for (const EstimatorCellMetrics& c : cols)
    if (c.estimator == name) return c;
  throw std::runtime_error("no column " + name);
}

TEST(EstimatorBenchmark, TrialEqualsSimulateSampledOfTheSameSeed) {
  for (const InitialEstimate start : {InitialEstimate::kGiven, InitialEstimate::kFromOutput}) {
  SCOPED_TRACE(benchmarkStartName(start));
  const BenchmarkPlant plant = tinyPaperPlant(start);
  const BenchmarkOptions o = tinyOptions();
  for (const BenchmarkSignal& signal : plant.signals) {
    for (int trial = 0; trial < o.trials; ++trial) {
      const std::vector<EstimatorCellMetrics> run =
          runBenchmarkTrial(plant, signal, 0.05, trial, o, defaultBenchmarkEstimators());
      ASSERT_EQ(run.size(), 4u);
      TrialInputs in = benchmarkTrialInputs(plant, signal, 0.05, trial, o);
      in.sampling.kalman.mode = KalmanMode::kBoth;  // the node's Kalman baselines, default q_v
      in.simulation.record = true;
      const SimulationResult direct = simulateSampled(plant.observer, in.simulation, in.sampling);
      ASSERT_TRUE(direct.kalman && direct.gdm);
      const EstimatorCellMetrics &c = column(run, "C-UIO"), &r = column(run, "R-UIO");
      const EstimatorCellMetrics &kf = column(run, "augmented KF"), &gdm = column(run, "GDM");
      EXPECT_NEAR(kf.transient_l2, direct.kalman->transient_l2, 1e-12);
      EXPECT_NEAR(kf.steady_rms, direct.kalman->steady_rms, 1e-12);
      EXPECT_NEAR(gdm.transient_l2, direct.gdm->transient_l2, 1e-12);
      EXPECT_NEAR(gdm.steady_rms, direct.gdm->steady_rms, 1e-12);
      // GDM's v̂ error from the recorded d̂_{k-1} against v held over [t_{k-1}, t_k].
      const TrialInputs again = benchmarkTrialInputs(plant, signal, 0.05, trial, o);  // a fresh walk
      const Trajectory& tr = direct.trajectory;
      double v_sq = 0.0;
      long v_count = 0;
      for (size_t k = 1; k < tr.t.size(); ++k) {
        const double v_held = again.simulation.v(tr.t[k - 1])(0);
        if (tr.t[k] > plant.transient + 1e-9) {
          v_sq += std::pow(tr.v_hat_gdm[k](0) - v_held, 2);
          ++v_count;
        }
      }
      EXPECT_NEAR(gdm.v_hat_rms, std::sqrt(v_sq / static_cast<double>(v_count)), 1e-12);
      EXPECT_TRUE(std::isfinite(kf.v_hat_rms));
      EXPECT_EQ(kf.resets, 0.0);
      EXPECT_NEAR(c.transient_l2, direct.baseline.transient_l2, 1e-12);
      EXPECT_NEAR(c.steady_rms, direct.baseline.steady_rms, 1e-12);
      EXPECT_NEAR(r.transient_l2, direct.reset.transient_l2, 1e-12);
      EXPECT_NEAR(r.steady_rms, direct.reset.steady_rms, 1e-12);
      EXPECT_EQ(r.resets, static_cast<double>(direct.resets.size()));
      EXPECT_EQ(c.resets, 0.0);
      EXPECT_TRUE(std::isnan(c.v_hat_rms) && std::isnan(r.v_hat_rms));  // the UIOs give no v̂ (yet)
      EXPECT_GE(c.cpu_us_per_sample, 0.0);
      EXPECT_GT(r.cpu_us_per_sample, 0.0);
      // The R-UIO is at work: it resets and beats its C-UIO's transient here (from y(0) the
      // paper's design gains nothing: the first measurement already did the first jump's work).
      if (start == InitialEstimate::kGiven) {
        EXPECT_GT(r.resets, 0.0);
        EXPECT_LT(r.transient_l2, c.transient_l2);
      }
    }
  }
  }
}

// from_output, hand case: the paper's C = [e1ᵀ; e3ᵀ], the box [-20, 20]³ (centre 0), so
// x̂(0) = c + C⁺(y(0) - C c) = (y1(0), 0, y2(0)) for every estimator at its first sample.
// The filters' k = 0 update leaves it there (zero innovation) and shrinks P(x1), P(x3) to
// below σ² while P(x2) keeps the box's 40²/12; zero starts every estimator at 0.
TEST(EstimatorBenchmark, FromOutputStartsEveryEstimatorFromTheFirstMeasurement) {
  const BenchmarkOptions o = tinyOptions(1);
  const double sigma = 0.05;
  const Vector y0 = (Vector(2) << 3.0, -4.0).finished();
  const Sample first{0.0, Vector::Zero(1), y0};
  for (const InitialEstimate start : {InitialEstimate::kGiven, InitialEstimate::kFromOutput}) {
    const BenchmarkPlant plant = tinyPaperPlant(start);
    const TrialInputs in = benchmarkTrialInputs(plant, plant.signals[0], sigma, 0, o);
    EXPECT_EQ(in.simulation.x_hat0_mode, start);
    const Vector expected = start == InitialEstimate::kFromOutput ? (Vector(3) << 3.0, 0.0, -4.0).finished()
                                                                  : Vector::Zero(3).eval();
    if (start == InitialEstimate::kFromOutput) {  // the honest box, not the trial's oracle box
      EXPECT_EQ(in.simulation.box_lower, Vector::Constant(3, -20.0));
      EXPECT_EQ(in.simulation.box_upper, Vector::Constant(3, 20.0));
    }
    for (const BenchmarkEstimatorKind& kind : defaultBenchmarkEstimators()) {
      SCOPED_TRACE(kind.name + " " + benchmarkStartName(start));
      std::unique_ptr<BenchmarkEstimator> e = kind.make(plant, in);
      e->process(first);
      if (kind.name == "C-UIO" || kind.name == "R-UIO" || start == InitialEstimate::kFromOutput)
        EXPECT_LT((e->estimate() - expected).norm(), 1e-9);
    }
    if (start != InitialEstimate::kFromOutput) continue;
    AugmentedKalmanOptions ko;
    ko.noise_sigma = sigma;
    AugmentedKalman kf(plant.observer.plant, ko);  // as the column starts it
    kf.reset(expected, initialCovariance(expected, in.simulation.box_lower, in.simulation.box_upper));
    kf.step(first);
    EXPECT_LT(kf.covariance()(0, 0), sigma * sigma);
    EXPECT_LT(kf.covariance()(2, 2), sigma * sigma);
    EXPECT_NEAR(kf.covariance()(1, 1), 40.0 * 40.0 / 12.0, 1e-6 * 40.0 * 40.0);
  }
}

TEST(EstimatorBenchmark, TrialInputsAreTheMonteCarloTrialsWithSeededNoiseAndWalk) {
  const BenchmarkPlant plant = tinyPaperPlant();
  const BenchmarkOptions o = tinyOptions(3);
  MonteCarloOptions mc;
  mc.trials = 3;
  mc.seed = 7;
  const Matrix X0 = monteCarloInitialStates(3, mc);
  for (int k = 0; k < 3; ++k) {
    const TrialInputs in = benchmarkTrialInputs(plant, plant.signals[1], 0.2, k, o);
    EXPECT_EQ(in.simulation.x_hat0_mode, InitialEstimate::kGiven);
    EXPECT_EQ((in.simulation.x0 - X0.col(k)).norm(), 0.0);
    EXPECT_EQ(in.simulation.x_hat0.norm(), 0.0);
    // x2 is not measured: x0 ± half_width 5; x1, x3 pinned (monteCarloTrialOptions).
    EXPECT_DOUBLE_EQ(in.simulation.box_lower(1), X0(1, k) - 5.0);
    EXPECT_DOUBLE_EQ(in.simulation.box_upper(1), X0(1, k) + 5.0);
    EXPECT_EQ(in.simulation.box_lower(0), X0(0, k));
    EXPECT_EQ(in.simulation.box_upper(2), X0(2, k));
    EXPECT_EQ(in.sampling.noise_seed, 7u + static_cast<unsigned>(k));
    EXPECT_EQ(in.sampling.noise_sigma, 0.2);
    EXPECT_EQ(in.sampling.sample_rate, 100.0);
    EXPECT_EQ(in.sampling.transient, 1.0);
    EXPECT_FALSE(in.sampling.reset_floor.has_value());  // the auto floor
    EXPECT_EQ(in.simulation.t_end, 3.0);
    // The walk of trial k is the generator seeded 4 + k.
    SignalGenerator walk = parseSignalGenerator(
        YAML::Load("{type: random_walk, sigma: 1, seed: " + std::to_string(4 + k) + "}"), "v", 1);
    for (int i = 0; i < 50; ++i) EXPECT_EQ(in.simulation.v(0.01 * i)(0), walk.at(0.01 * i)(0));
  }
  expectErrorNaming("trials", [&] { benchmarkTrialInputs(plant, plant.signals[0], 0.0, 3, o); });
}

TEST(EstimatorBenchmark, AListSignalIsTheSumOfItsParts) {
  BenchmarkPlant plant = tinyPaperPlant();
  const BenchmarkSignal steps = parseBenchmarkSignal(
      "steps", YAML::Load("[{type: step, initial: 0, final: 5, time: 3}, {type: step, initial: 0, final: -5, time: 20}]"),
      1, "plants/paper/signals/steps");
  const TrialInputs in = benchmarkTrialInputs(plant, steps, 0.0, 0, tinyOptions());
  EXPECT_EQ(in.simulation.v(1.0)(0), 0.0);
  EXPECT_EQ(in.simulation.v(10.0)(0), 5.0);
  EXPECT_EQ(in.simulation.v(25.0)(0), 0.0);
}

TEST(EstimatorBenchmark, CellIsTheMeanOfItsTrials) {
  BenchmarkPlant plant = tinyPaperPlant();
  plant.signals.resize(1);
  const BenchmarkOptions o = tinyOptions(2);
  int progress_calls = 0;
  const std::vector<BenchmarkCell> cells = runBenchmark({plant}, o, defaultBenchmarkEstimators(),
                                                        [&](int done, int total) {
                                                          ++progress_calls;
                                                          EXPECT_EQ(total, 2);
                                                          EXPECT_EQ(done, progress_calls);
                                                        });
  ASSERT_EQ(cells.size(), 2u);  // one signal x two sigmas
  EXPECT_EQ(progress_calls, 2);
  for (const BenchmarkCell& cell : cells) {
    EXPECT_EQ(cell.plant, "paper");
    EXPECT_EQ(cell.signal, "slow_sine");
    const auto a = runBenchmarkTrial(plant, plant.signals[0], cell.noise_sigma, 0, o, defaultBenchmarkEstimators());
    const auto b = runBenchmarkTrial(plant, plant.signals[0], cell.noise_sigma, 1, o, defaultBenchmarkEstimators());
    ASSERT_EQ(cell.estimators.size(), 4u);
    for (size_t i = 0; i < 4; ++i) {
      const EstimatorCellMetrics& e = cell.estimators[i];
      EXPECT_NEAR(e.transient_l2, 0.5 * (a[i].transient_l2 + b[i].transient_l2), 1e-12);
      EXPECT_NEAR(e.steady_rms, 0.5 * (a[i].steady_rms + b[i].steady_rms), 1e-12);
      EXPECT_EQ(e.transient_l2_max, std::max(a[i].transient_l2, b[i].transient_l2));
      EXPECT_NEAR(e.resets, 0.5 * (a[i].resets + b[i].resets), 1e-12);
      if (i >= 2) EXPECT_NEAR(e.v_hat_rms, 0.5 * (a[i].v_hat_rms + b[i].v_hat_rms), 1e-12);
    }
  }
  EXPECT_NE(cells[0].noise_sigma, cells[1].noise_sigma);
}

// An estimator of the extension point: x̂ = 0 always and v̂ = 0, so its v̂ error is the RMS
// of the held v over the steady samples, computed here from the signal alone.
class ZeroEstimator : public BenchmarkEstimator {
 public:
  explicit ZeroEstimator(long n) : zero_(Vector::Zero(n)) {}
  void process(const Sample&) override {}
  const Vector& estimate() const override { return zero_; }
  bool hasInputEstimate() const override { return true; }
  Vector inputEstimate() const override { return Vector::Zero(1); }

 private:
  Vector zero_;
};

TEST(EstimatorBenchmark, InputEstimateErrorIsTheRmsOfTheHeldInputAfterTheTransient) {
  const BenchmarkPlant plant = tinyPaperPlant();
  const BenchmarkOptions o = tinyOptions(1);
  const std::vector<BenchmarkEstimatorKind> kinds = {
      {"zero", [](const BenchmarkPlant& p, const TrialInputs&) -> std::unique_ptr<BenchmarkEstimator> {
         return std::make_unique<ZeroEstimator>(p.observer.plant.n());
       }}};
  const auto run = runBenchmarkTrial(plant, plant.signals[0], 0.0, 0, o, kinds);
  ASSERT_EQ(run.size(), 1u);
  double sum = 0.0;
  long count = 0;
  for (long k = 101; k <= 300; ++k) {  // t_k > 1 s, v held over [t_{k-1}, t_k]
    const double v = 0.2 + 0.5 * std::sin(2 * M_PI * 0.3 * 0.01 * static_cast<double>(k - 1));
    sum += v * v;
    ++count;
  }
  EXPECT_NEAR(run[0].v_hat_rms, std::sqrt(sum / static_cast<double>(count)), 1e-12);
  EXPECT_EQ(run[0].resets, 0.0);
  // x̂ = 0: its steady RMS is the RMS of ‖x‖ after the transient, as simulateSampled's truth.
  const TrialInputs in = benchmarkTrialInputs(plant, plant.signals[0], 0.0, 0, o);
  SimulationOptions sim = in.simulation;
  sim.record = true;
  const SimulationResult direct = simulateSampled(plant.observer, sim, in.sampling);
  double x_sq = 0.0;
  long x_count = 0;
  for (size_t k = 0; k < direct.trajectory.t.size(); ++k)
    if (direct.trajectory.t[k] > 1.0 + 1e-9) {
      x_sq += direct.trajectory.x[k].squaredNorm();
      ++x_count;
    }
  EXPECT_NEAR(run[0].steady_rms, std::sqrt(x_sq / static_cast<double>(x_count)), 1e-9);
}

TEST(EstimatorBenchmark, BadOptionsAreNamed) {
  BenchmarkOptions o = tinyOptions();
  o.trials = 0;
  expectErrorNaming("trials", [&] { o.validate(); });
  o = tinyOptions();
  o.noise_sigmas = {};
  expectErrorNaming("noise_sigmas", [&] { o.validate(); });
  o.noise_sigmas = {0.1, -0.1};
  expectErrorNaming("noise_sigmas", [&] { o.validate(); });
  o.noise_sigmas = {NAN};
  expectErrorNaming("noise_sigmas", [&] { runBenchmark({tinyPaperPlant()}, o, defaultBenchmarkEstimators()); });

  BenchmarkPlant p = tinyPaperPlant();
  p.t_end = 1.0;  // = transient: no steady samples
  expectErrorNaming("plants/paper/t_end", [&] { p.validate(); });
  p = tinyPaperPlant();
  p.sample_rate = 0.0;
  expectErrorNaming("plants/paper/sample_rate", [&] { p.validate(); });
  p = tinyPaperPlant();
  p.transient = -1.0;
  expectErrorNaming("plants/paper/transient", [&] { p.validate(); });
  p = tinyPaperPlant();
  p.signals = {};
  expectErrorNaming("plants/paper/signals", [&] { p.validate(); });
  const auto parse = [](const char* spec, long m) {
    return parseBenchmarkSignal("bad", YAML::Load(spec), m, "plants/paper/signals/bad");
  };
  expectErrorNaming("plants/paper/signals/bad/type", [&] { parse("{type: triangle}", 1); });
  expectErrorNaming("plants/paper/signals/bad: an empty list", [&] { parse("[]", 1); });
  expectErrorNaming("plants/paper/signals/bad: expected a signal", [&] { parse("7", 1); });
  expectErrorNaming("plants/paper/signals/bad/2", [&] { parse("[{type: sine}, {type: sine, amplitude: [1, 2]}]", 1); });
  p.signals = {BenchmarkSignal{"bad", YAML::Load("{type: sine}"), {}}};  // no parts: not parsed
  expectErrorNaming("plants/paper/signals/bad", [&] { p.validate(); });
  p.signals = {parse("[{type: sine}, {type: sine, amplitude: [1, 2]}]", 2)};  // two entries, the paper's m = 1
  expectErrorNaming("plants/paper/signals/bad: part 1 has 2 entries, expected 1", [&] { p.validate(); });
  p = tinyPaperPlant();
  p.monte_carlo.half_width = -1.0;
  expectErrorNaming("half_width", [&] { p.validate(); });
  expectErrorNaming("plants", [&] { runBenchmark({}, tinyOptions(), defaultBenchmarkEstimators()); });
  expectErrorNaming("estimators", [&] { runBenchmark({tinyPaperPlant()}, tinyOptions(), {}); });
}

TEST(EstimatorBenchmark, TheSuiteFileLoadsAndBadFilesAreNamed) {
  const BenchmarkSuite suite = loadBenchmarkSuite(sourcePath("config/benchmark.yaml"));
  ASSERT_EQ(suite.plants.size(), 3u);
  for (const BenchmarkPlant& p : suite.plants) EXPECT_EQ(p.x_hat0_mode, InitialEstimate::kFromOutput) << p.name;
  EXPECT_EQ(suite.plants[0].name, "paper");
  EXPECT_EQ(suite.plants[1].name, "dc_motor");
  EXPECT_EQ(suite.plants[2].name, "vehicle_lateral");
  for (const BenchmarkPlant& p : suite.plants) {
    ASSERT_EQ(p.signals.size(), 5u) << p.name;
    EXPECT_EQ(p.signals[0].name, "slow_sine");   // the file's order
    EXPECT_EQ(p.signals[4].name, "random_walk");
  }
  EXPECT_EQ(suite.options.noise_sigmas, (std::vector<double>{0.0, 0.01, 0.05, 0.2}));
  // The paper plant's monte_carlo: defaults ([-20, 20]^3, half width 5); the motor's own box.
  EXPECT_EQ(suite.plants[1].monte_carlo.box_upper(0), 10.0);
  EXPECT_EQ(suite.plants[1].monte_carlo.half_width, 2.0);

  TempDir dir;
  const std::string plant = sourcePath("config/paper_example_plant.yaml");
  const std::string observer = sourcePath("config/paper_example_observer.yaml");
  const auto suiteWith = [&](const std::string& plants) {
    write(dir.file("b.yaml"), "trials: 1\nplants:\n" + plants);
    return dir.file("b.yaml");
  };
  const std::string good = "  - {name: a, plant: " + plant + ", observer: " + observer +
                           ", t_end: 2, transient: 1, signals: {zero: {type: constant}}}\n";
  EXPECT_EQ(loadBenchmarkSuite(suiteWith(good)).plants.size(), 1u);
  EXPECT_EQ(loadBenchmarkSuite(suiteWith(good)).plants[0].sample_rate, 100.0);  // the paper declares none
  expectErrorNaming("plants/2/name", [&] { loadBenchmarkSuite(suiteWith(good + good)); });
  expectErrorNaming("plants/1/observer", [&] {
    loadBenchmarkSuite(suiteWith("  - {name: a, plant: " + plant + ", signals: {z: {type: constant}}}\n"));
  });
  expectErrorNaming("plants/1/observer", [&] {  // the motor's observer for the paper plant
    loadBenchmarkSuite(suiteWith("  - {name: a, plant: " + plant + ", observer: " +
                                 sourcePath("config/dc_motor_observer.yaml") + ", signals: {z: {type: constant}}}\n"));
  });
  expectErrorNaming("plants/1/signals", [&] {
    loadBenchmarkSuite(suiteWith("  - {name: a, plant: " + plant + ", observer: " + observer + "}\n"));
  });
  expectErrorNaming("plants/a/t_end", [&] {
    loadBenchmarkSuite(suiteWith("  - {name: a, plant: " + plant + ", observer: " + observer +
                                 ", t_end: 5, transient: 10, signals: {z: {type: constant}}}\n"));
  });
  expectErrorNaming("'t_ned'; did you mean 't_end'", [&] {  // a typo is refused, not ignored
    loadBenchmarkSuite(suiteWith("  - {name: a, plant: " + plant + ", observer: " + observer +
                                 ", t_ned: 5, signals: {z: {type: constant}}}\n"));
  });
  // x_hat0: from_output by default, zero for the suite, a plant's own key wins; bad values named.
  EXPECT_EQ(loadBenchmarkSuite(suiteWith(good)).plants[0].x_hat0_mode, InitialEstimate::kFromOutput);
  write(dir.file("z.yaml"), "trials: 1\nx_hat0: zero\nplants:\n" + good +
                                "  - {name: b, x_hat0: from_output, plant: " + plant + ", observer: " + observer +
                                ", t_end: 2, transient: 1, signals: {zero: {type: constant}}}\n");
  const BenchmarkSuite mixed = loadBenchmarkSuite(dir.file("z.yaml"));
  EXPECT_EQ(mixed.plants[0].x_hat0_mode, InitialEstimate::kGiven);
  EXPECT_EQ(mixed.plants[1].x_hat0_mode, InitialEstimate::kFromOutput);
  write(dir.file("y.yaml"), "trials: 1\nx_hat0: zeros\nplants:\n" + good);
  expectErrorNaming("x_hat0: expected zero or from_output, got 'zeros'", [&] { loadBenchmarkSuite(dir.file("y.yaml")); });
  expectErrorNaming("plants/1/x_hat0: expected zero or from_output, got 'given'", [&] {
    loadBenchmarkSuite(suiteWith("  - {name: a, x_hat0: given, plant: " + plant + ", observer: " + observer +
                                 ", signals: {z: {type: constant}}}\n"));
  });
  write(dir.file("f.yaml"), "trails: 3\nplants: []\n");
  expectErrorNaming("did you mean 'trials'", [&] { loadBenchmarkSuite(dir.file("f.yaml")); });
  write(dir.file("c.yaml"), "trials: 0\nplants: []\n");
  expectErrorNaming("trials", [&] { loadBenchmarkSuite(dir.file("c.yaml")); });
  write(dir.file("d.yaml"), "seed: -1\nplants: []\n");
  expectErrorNaming("seed", [&] { loadBenchmarkSuite(dir.file("d.yaml")); });
  write(dir.file("e.yaml"), "trials: 1\n");
  expectErrorNaming("plants", [&] { loadBenchmarkSuite(dir.file("e.yaml")); });
  try {
    loadBenchmarkSuite(dir.file("missing.yaml"));
    FAIL() << "a missing file must throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
  }
}

TEST(EstimatorBenchmark, SampledColumnsRunTheDiscreteDesignOfTheCellsNoise) {
  // The suite's three plants carry a sampled and a noise-free discrete design: two more
  // columns after the R-UIO, the noise-free design in the σ = 0 cells.
  const BenchmarkSuite suite = loadBenchmarkSuite(sourcePath("config/benchmark.yaml"));
  const std::vector<BenchmarkEstimatorKind> kinds = benchmarkEstimatorsFor(suite.plants);
  ASSERT_EQ(kinds.size(), 6u);
  EXPECT_EQ(kinds[2].name, "sampled C-UIO");
  EXPECT_EQ(kinds[3].name, "sampled R-UIO");
  EXPECT_EQ(defaultBenchmarkEstimators().size(), 4u);
  EXPECT_EQ(benchmarkEstimatorsFor({tinyPaperPlant()}).size(), 4u);  // a plant without one: the four
  BenchmarkPlant plant = tinyPaperPlant(InitialEstimate::kFromOutput);
  plant.sampled_observer = suite.plants[0].sampled_observer;
  plant.noise_free_observer = suite.plants[0].noise_free_observer;
  plant.t_end = 40.0;  // the quiet gain's time constant is about a second, from a box of ±20
  plant.transient = 20.0;
  ASSERT_TRUE(plant.sampled_observer && plant.noise_free_observer);
  EXPECT_EQ(&plant.sampledFor(0.0), &*plant.noise_free_observer);
  EXPECT_EQ(&plant.sampledFor(0.05), &*plant.sampled_observer);
  const BenchmarkOptions o = tinyOptions(1);
  const auto noisy = runBenchmarkTrial(plant, plant.signals[0], 0.05, 0, o, kinds);
  // The discrete minimum-variance design: the sampled C-UIO at GDM's steady RMS (5 %), half
  // the continuous C-UIO's; the resets do not raise it.
  EXPECT_LT(column(noisy, "sampled C-UIO").steady_rms, 1.05 * column(noisy, "GDM").steady_rms);
  EXPECT_LT(column(noisy, "sampled C-UIO").steady_rms, 0.6 * column(noisy, "C-UIO").steady_rms);
  EXPECT_LT(column(noisy, "sampled R-UIO").steady_rms, 1.02 * column(noisy, "sampled C-UIO").steady_rms);
  // Noise-free the fast discrete design is exact after its first samples.
  const auto exact = runBenchmarkTrial(plant, plant.signals[0], 0.0, 0, o, kinds);
  EXPECT_LT(column(exact, "sampled R-UIO").steady_rms, 1e-9);
  EXPECT_LT(column(exact, "sampled R-UIO").transient_l2, 1.05 * column(exact, "GDM").transient_l2);
  // A discrete design made for another rate, or a continuous one, is refused naming both rates.
  plant.sample_rate = 50.0;
  expectErrorNaming("designed for 100 Hz, the plant is sampled at 50 Hz", [&] { plant.validate(); });
  plant.sample_rate = 100.0;
  plant.sampled_observer = paperObserver();
  expectErrorNaming("plants/paper/sampled_observer", [&] { plant.validate(); });
  // The suite file: a noise-free design needs its sampled one; a wrong plant is named.
  TempDir dir;
  const std::string p = sourcePath("config/paper_example_plant.yaml"), obs = sourcePath("config/paper_example_observer.yaml");
  write(dir.file("s.yaml"), "trials: 1\nplants:\n  - {name: a, plant: " + p + ", observer: " + obs +
                                ", noise_free_observer: " + sourcePath("config/paper_noise_free_observer.yaml") +
                                ", t_end: 2, transient: 1, signals: {zero: {type: constant}}}\n");
  expectErrorNaming("plants/1/sampled_observer", [&] { loadBenchmarkSuite(dir.file("s.yaml")); });
  write(dir.file("t.yaml"), "trials: 1\nplants:\n  - {name: a, plant: " + p + ", observer: " + obs +
                                ", sampled_observer: " + sourcePath("config/dc_motor_sampled_observer.yaml") +
                                ", t_end: 2, transient: 1, signals: {zero: {type: constant}}}\n");
  expectErrorNaming("plants/1/sampled_observer", [&] { loadBenchmarkSuite(dir.file("t.yaml")); });
}

}  // namespace
}  // namespace reset_uio
