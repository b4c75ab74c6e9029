#pragma once
// Monte Carlo comparison of the R-UIO against its C-UIO (Section Simulation, Tables
// feas-sol and performance-index-percent), over simulate() (simulator.h):
//   x(0) ~ U[box] (default [-20, 20]ⁿ, fixed seed), x̂(0) = 0; each uncertain state's
//   interval is its true value ± half_width (default 5), the other states are pinned to
//   their true value; per run ‖e‖₂ and the 2 % settling time of both observers and the
//   improvement 100·(C-UIO - R-UIO)/C-UIO in percent.
//   With x_hat0_mode from_output, x̂(0) and the vertices come from y(0) instead, and the
//   observer is given the honest box, the whole x(0) box: the per-trial box above is centred
//   on the truth, so from y(0) it would hand the observer x̂(0) = x(0) (an oracle).
// Reported: the share of runs improving ‖e‖₂ / T_s / both by more than 1 % (Table
// feas-sol rows 5-6), the bands 0-20 … 80-100 % (runs below 20 %, worse ones included,
// fall in the first band, ≥ 80 % in the last; as the paper's rows, which sum to 100), the
// averages, and the share that got worse by more than 1 % (the paper omits it).
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "reset_uio/core/model/initial_box.h"
#include "reset_uio/core/observer/observer_config.h"
#include "reset_uio/core/simulation/sampled_simulation.h"
#include "reset_uio/core/simulation/simulator.h"

namespace reset_uio {

struct MonteCarloOptions {
  int trials = 1000;
  std::uint64_t seed = 1;
  Vector box_lower, box_upper;     // of x(0); empty = [-20, 20]ⁿ
  double half_width = 5.0;         // interval of an uncertain state around its true value
  std::vector<int> uncertain;      // 0-based state indices; empty = defaultUncertainStates(C)
  bool uncertain_given = false;    // true: use `uncertain` even if empty (all pinned)
  SupervisorOptions supervisor;    // law, ε
  SettlingOptions settling;
  Vector x_hat0;                   // x̂(0) of every trial when given; empty = 0 (the paper)
  InitialEstimate x_hat0_mode = InitialEstimate::kGiven;  // from_output: see above
  double slab_k = kDefaultSlabK;   // from_output on the sampled path: δ = slab_k · noise_sigma
  double t_end = 20.0, dt = 0.05;  // dt only sets the step; resets are located inside it
  double improvement_threshold = 1.0;  // percent: "improved" means by more than this
  int jobs = 1;                    // processes for the trials (fork_pool.h)
  // sampling.sampled(): every trial runs simulateSampled() instead of simulate(), trial k
  // (0-based) with the noise seed sampling.noise_seed + k (reproducible for any `jobs`).
  SamplingOptions sampling;
  // Makes the u and v of one trial (a fresh generator per trial: random walks are
  // stateful); empty = zero inputs.
  std::function<SignalFn()> make_u, make_v;
  void validate(int n) const;      // Error(kConfig, "monte_carlo/..." or "jobs") naming the option
};

// States not measured directly: i whose unit vector e_iᵀ is not a row of C (paper: x2).
std::vector<int> defaultUncertainStates(const Matrix& C);

struct RunComparison {
  RunMetrics baseline, reset;
  std::optional<RunMetrics> kalman, gdm;  // sampling.kalman: the Kalman baselines (kalman.md)
  double l2_improvement = 0.0, ts_improvement = 0.0;  // percent
  int resets = 0;
};

struct MonteCarloSummary {
  int trials = 0;
  ResetLaw law = ResetLaw::kMax;
  // percent of runs
  double l2_improved_share = 0.0, ts_improved_share = 0.0, both_improved_share = 0.0;
  double l2_worse_share = 0.0, ts_worse_share = 0.0, worse_share = 0.0;  // worse: either
  std::array<double, 5> l2_bands{}, ts_bands{};
  // averages over runs (improvements in percent)
  double avg_l2_improvement = 0.0, avg_ts_improvement = 0.0;
  double avg_l2_baseline = 0.0, avg_l2_reset = 0.0, avg_ts_baseline = 0.0, avg_ts_reset = 0.0;
  double avg_resets = 0.0;
  double resets_per_second = 0.0;  // avg_resets / t_end
  // Sampled runs only (MonteCarloOptions::sampling): averages over runs of the transient
  // ‖e‖₂ and of the steady-state RMS of ‖e‖ (RunMetrics), per observer.
  bool sampled = false;
  double avg_transient_l2_baseline = 0.0, avg_transient_l2_reset = 0.0;
  double avg_steady_rms_baseline = 0.0, avg_steady_rms_reset = 0.0;
  double avg_transient_l2_improvement = 0.0;  // percent, per-run average
  // avg_steady_rms_reset / avg_steady_rms_baseline (1 = as quiet as the C-UIO); 1 when both are 0.
  double steadyRmsRatio() const;
  // ... and of the Kalman baselines when sampling.kalman has them on (kalman_baselines.h).
  bool kalman = false, gdm = false;
  double avg_transient_l2_kalman = 0.0, avg_steady_rms_kalman = 0.0;
  double avg_transient_l2_gdm = 0.0, avg_steady_rms_gdm = 0.0;
};

// Band index of an improvement in percent: < 20 → 0, [20, 40) → 1, … , ≥ 80 → 4.
int improvementBand(double improvement_percent);

// The box x(0) is drawn from: options.box_lower/upper, or [-20, 20]ⁿ when empty.
InitialBox monteCarloBox(int n, const MonteCarloOptions& options);

// The x(0) of every trial, in order (n × trials); the same for every design and law.
Matrix monteCarloInitialStates(int n, const MonteCarloOptions& options);

// The simulation of one trial from x0, as runMonteCarlo sets it up: x̂(0) = 0, the box
// x0 ± half_width on the uncertain states (the others pinned to x0), the options'
// supervisor, settling, t_end, dt and inputs (make_u, make_v); record off.
SimulationOptions monteCarloTrialOptions(const ObserverConfig& config, const MonteCarloOptions& options,
                                         const Vector& x0);

using TrialProgress = std::function<void(int done, int total)>;
MonteCarloSummary runMonteCarlo(const ObserverConfig& config, const MonteCarloOptions& options,
                                const TrialProgress& progress = {},
                                std::vector<RunComparison>* runs = nullptr);

// Ranking of designs by their Monte Carlo summary (design command).
enum class RankCriterion {
  kBoth,      // share improving both ‖e‖₂ and T_s by > 1 % (the paper's choice), ties: avg ‖e‖₂
  kL2Share,   // share improving ‖e‖₂ by > 1 %, ties: avg ‖e‖₂
  kAvgL2,     // average ‖e‖₂ improvement, ties: share improving both
  kAvgTs,     // average T_s improvement, ties: avg ‖e‖₂
  // Sampled, noisy Monte Carlo only (MonteCarloSummary::sampled):
  kSteadyRms, // first the points whose steady RMS is within kSteadyRmsTolerance of the C-UIO's
              // (issue goal: ≤ 1.02×), among them the best average transient ‖e‖₂ improvement;
              // ties: fewer resets per second. Outside the tolerance: the lower RMS ratio first.
  kResetRate  // average transient ‖e‖₂ improvement (%) - reset_penalty · resets per second:
              // a reset has to buy reset_penalty % of transient improvement per reset/s
};
constexpr double kSteadyRmsTolerance = 1.02;   // steady RMS(R-UIO) / steady RMS(C-UIO)
constexpr double kDefaultResetPenalty = 1.0;   // percent per (reset per second)
RankCriterion rankCriterionFromString(const std::string& name);  // Error(kConfig, "criterion")
std::string toString(RankCriterion criterion);
bool needsSampling(RankCriterion criterion);  // kSteadyRms, kResetRate
// design's default: kSteadyRms when the Monte Carlo is sampled with noise declared (σ > 0),
// else the paper's kBoth. One rule for the plant file's keys and the CLI's flags.
RankCriterion defaultCriterion(const SamplingOptions& sampling);
// true when a ranks strictly better than b (reset_penalty: kResetRate only).
bool ranksBetter(const MonteCarloSummary& a, const MonteCarloSummary& b, RankCriterion criterion,
                 double reset_penalty = kDefaultResetPenalty);

}  // namespace reset_uio
