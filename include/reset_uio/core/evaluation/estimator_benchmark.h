#pragma once
// The estimator benchmark (`ruio_design benchmark`): which estimator a plant
// with an unknown input wants. Per plant, per unknown input v (a signal of
// signal_generator.h) and per noise σ, `trials` runs of the node's sampled path
// (sampled_simulation.h): the plant sampled exactly at its rate by SampledPlant (u = 0, v
// held over each step, y + white noise of std σ), every estimator fed the same samples.
// Trial k (0-based) starts from the k-th x(0) of monteCarloInitialStates (the plant's
// monte_carlo: box, `seed`) with the Monte Carlo trial's x̂(0) and box of x(0)
// (monteCarloTrialOptions) for the plant's x_hat0 (BenchmarkStart), noise seed `seed + k`, and a random
// walk v seeded with its own seed + k; the same k gives the same x(0), noise and walk in
// every cell, so the cells differ only in v and σ.
// Per estimator and cell, means over the trials of: the transient ‖e‖₂ over [0, transient]
// and the steady RMS of ‖e‖ after it (sampled_metrics.h, as simulateSampled), the RMS of
// ‖v̂ - v‖ after the transient (v the value held over the last interval, which v̂ estimates;
// NaN for an estimator without v̂), the resets per run, and the CPU time per sample of the
// estimator's own step (std::chrono::steady_clock around it; indicative only: it depends on
// the machine and its load).
// The estimators are BenchmarkEstimator's (the extension point): a new column is a subclass
// and an entry in defaultBenchmarkEstimators().
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "reset_uio/core/evaluation/monte_carlo.h"
#include "reset_uio/core/observer/observer_config.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/simulation/sampled_simulation.h"
#include "reset_uio/core/simulation/signal_generator.h"

namespace reset_uio {

// One unknown input of the benchmark: a SignalGenerator map ({type: sine, ...}) or a list
// of them, which is their sum (steps: a step up and a later step down); parseBenchmarkSignal
// (io/benchmark_suite_io.h) reads it.
struct BenchmarkSignal {
  std::string name;  // a column of the table, e.g. "slow_sine"
  YAML::Node spec;   // as the suite file wrote it (the report shows it)
  std::vector<SignalGenerator> parts;  // v = their sum; trial k advances a random walk's seed by k
};

// How every estimator of a plant starts (the suite's key x_hat0: zero | from_output):
//   from_output (default; what users run, output_initialization.h): every estimator from
//     x̂(0) = c + C⁺ (y(0) - C c) (c the box centre) on the whole x(0) box; the R-UIO's vertex
//     set = that box cut by the slab |C x - y(0)| ≤ slab_k σ (SampledEstimator's from_output);
//     the Kalman filters from the same x̂(0) with P0 = initialCovariance(x̂(0), box), as
//     KalmanBaselines starts them beside the node's R-UIO: their k = 0 update with y(0) (R =
//     σ² I) then shrinks P along the measured directions to ≤ σ², the slab's Gaussian form.
//     Same box, same y(0), same σ for all four: no estimator knows more than another.
//   zero (the paper's protocol): x̂(0) = 0 for all, the UIOs' vertex set the Monte Carlo
//     trial's box (measured states pinned to the truth, the others ± half_width), the
//     filters P0 = initialCovariance(0, that box) (as above).
// "zero" | "from_output"; Error(kConfig, path) naming both otherwise.
InitialEstimate benchmarkStartFromString(const std::string& text, const std::string& path);
const char* benchmarkStartName(InitialEstimate mode);  // "zero" | "from_output"

struct BenchmarkPlant {
  std::string name;
  InitialEstimate x_hat0_mode = InitialEstimate::kFromOutput;  // see benchmarkStartFromString
  std::string plant_file, observer_file;  // where they came from (loadBenchmarkSuite), for the report
  ObserverConfig observer;        // the R-UIO of design (its C-UIO is the C-UIO column)
  // The sampled-data R-UIO (domain: discrete) at this plant's rate, the "sampled" columns:
  // sampled_observer (designed for noise, min_variance) in the σ > 0 cells, noise_free_observer
  // (deadbeat or the optimal fastest start; if given, else sampled_observer) in the noise-free
  // ones, as a user picks the design for the σ the sensor has. Empty: no sampled columns
  // (benchmarkEstimatorsFor).
  std::optional<ObserverConfig> sampled_observer, noise_free_observer;
  std::string sampled_observer_file, noise_free_observer_file;
  // The sampled design of a cell of noise σ (the noise-free one at σ = 0 when there is one).
  const ObserverConfig& sampledFor(double noise_sigma) const;
  MonteCarloOptions monte_carlo;  // the plant's monte_carlo: section (box, half_width, uncertain)
  double sample_rate = 100.0;     // Hz
  double t_end = 60.0;            // seconds per run
  double transient = 10.0;        // seconds: the transient window [0, transient]
  std::vector<BenchmarkSignal> signals;
  // Error(kConfig) naming "plants/<name>/<field>" (a signal without parts, or parts not of m entries).
  void validate() const;
};

struct BenchmarkOptions {
  int trials = 10;
  std::uint64_t seed = 1;
  std::vector<double> noise_sigmas = {0.0, 0.01, 0.05, 0.2};  // units of y
  void validate() const;  // Error(kConfig) naming "trials" or "noise_sigmas"
};

// The simulateSampled() inputs of one trial (record off): x(0), x̂(0), the box of x(0), the
// supervisor, t_end and v of `simulation`; rate, σ, noise seed and transient of
// `sampling`. Every estimator of the trial starts from them; simulateSampled() on them
// gives the C-UIO's and R-UIO's indices of runBenchmarkTrial (test_estimator_benchmark).
struct TrialInputs {
  SimulationOptions simulation;
  SamplingOptions sampling;
};

// One estimator on the benchmark's samples, processed in order from k = 0.
class BenchmarkEstimator {
 public:
  virtual ~BenchmarkEstimator() = default;
  virtual void process(const Sample& sample) = 0;  // the step the runner times
  virtual const Vector& estimate() const = 0;      // x̂(t_k)
  virtual bool hasInputEstimate() const { return false; }
  virtual Vector inputEstimate() const { return Vector(); }  // v̂ over [t_{k-1}, t_k]
  virtual long resets() const { return 0; }                  // since k = 0
};

struct BenchmarkEstimatorKind {
  std::string name;  // the table's column, e.g. "R-UIO"
  std::function<std::unique_ptr<BenchmarkEstimator>(const BenchmarkPlant&, const TrialInputs&)> make;
};

// In this order: C-UIO (the R-UIO's ResetObserver without A_R, as SampledEstimator's
// baseline), R-UIO (the SampledEstimator the node runs; its step also flows its C-UIO, so
// its CPU time includes the C-UIO's), "augmented KF" (augmented_kalman.h, the default q_v)
// and "GDM" (gillijns_de_moor.h), both started as KalmanBaselines starts them (x̂(0), P0 =
// initialCovariance over the trial's box) and giving v̂.
std::vector<BenchmarkEstimatorKind> defaultBenchmarkEstimators();
// The default four and, when every plant has a sampled_observer, "sampled C-UIO" (its C-UIO:
// the discrete map alone) and "sampled R-UIO" (the SampledEstimator on it) after the R-UIO.
std::vector<BenchmarkEstimatorKind> benchmarkEstimatorsFor(const std::vector<BenchmarkPlant>& plants);

struct EstimatorCellMetrics {
  std::string estimator;
  double transient_l2 = 0.0, steady_rms = 0.0;  // means over the trials (units of x · √s, of x)
  double transient_l2_max = 0.0;                // the worst trial's transient ‖e‖₂
  double v_hat_rms = 0.0;                       // mean RMS of ‖v̂ - v‖ (units of v); NaN: no v̂
  double resets = 0.0;                          // mean per run
  double cpu_us_per_sample = 0.0;               // mean over every sample of every trial
};

struct BenchmarkCell {
  std::string plant, signal;
  double noise_sigma = 0.0;
  std::vector<EstimatorCellMetrics> estimators;  // in the order of the kinds
};

// The metrics of one trial of one cell (the cell averages these), per estimator.
std::vector<EstimatorCellMetrics> runBenchmarkTrial(const BenchmarkPlant& plant, const BenchmarkSignal& signal,
                                                    double noise_sigma, int trial, const BenchmarkOptions& options,
                                                    const std::vector<BenchmarkEstimatorKind>& kinds);

// Trial `trial` (0-based) of a cell, as the header describes; Error naming the field.
TrialInputs benchmarkTrialInputs(const BenchmarkPlant& plant, const BenchmarkSignal& signal, double noise_sigma,
                                 int trial, const BenchmarkOptions& options);

using BenchmarkProgress = std::function<void(int done, int total)>;  // cells
// Every cell, plant by plant, signal by signal, σ by σ. Validates first (Error naming the
// field); serial, so that the CPU times are not shared with a second worker.
std::vector<BenchmarkCell> runBenchmark(const std::vector<BenchmarkPlant>& plants, const BenchmarkOptions& options,
                                        const std::vector<BenchmarkEstimatorKind>& kinds,
                                        const BenchmarkProgress& progress = {});

// The suite file (config/benchmark.yaml): loadBenchmarkSuite (io/benchmark_suite_io.h).
struct BenchmarkSuite {
  BenchmarkOptions options;
  std::vector<BenchmarkPlant> plants;
};

}  // namespace reset_uio
