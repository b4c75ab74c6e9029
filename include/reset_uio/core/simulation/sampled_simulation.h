#pragma once
// The sampled counterpart of simulate() (simulator.h), as the node runs it: the plant
// sampled exactly at a fixed rate by SampledPlant (u, v held over each step, y + white
// Gaussian noise of std noise_sigma, seeded) feeds the very SampledEstimator the node runs
// (R-UIO beside its C-UIO, noise_sigma passed on so the auto reset floor applies), and,
// with SamplingOptions::kalman, the Kalman baselines on the same samples (KalmanBaselines).
// The errors e_k = x̂(t_k) - x(t_k) are known at the samples only, so the indices are over
// samples: ‖e‖₂² = trapezoid rule of ‖e_k‖² over [0, t_end] (over [0, transient] for the
// transient index), the steady-state RMS = sqrt(mean ‖e_k‖² over t_k > transient), the
// settling time = the last t_k with ‖e_k‖ above the threshold. Units: seconds, units of x.
// The trajectory records the certified intervals the estimator gives at each sample
// (SampledEstimator::interval(), baselineInterval(): the hulls widened for sampling and noise).
#include <cstdint>
#include <optional>

#include "reset_uio/core/baselines/kalman_options.h"
#include "reset_uio/core/observer/observer_config.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/simulation/simulator.h"

namespace reset_uio {

struct SamplingOptions {
  double sample_rate = 0.0;       // Hz; 0 = the continuous simulate() (no samples)
  double noise_sigma = 0.0;       // std of the white noise on each y (units of y)
  std::uint64_t noise_seed = 1;   // the noise's seed (a run is reproducible from it)
  // Relative sample-time jitter: period k is h(1 + U(-j, j)), uniform, seeded by noise_seed
  // (its own stream); the plant steps exactly over it, the stamps are its sums. 0 = fixed rate.
  double sample_jitter = 0.0;
  double transient = 10.0;        // seconds: the transient window [0, transient]
  std::optional<double> reset_floor;  // V_floor; empty = auto (noise_floor.h), 0 = off
  KalmanOptions kalman;           // Kalman baselines on the same samples; none by default
  bool sampled() const { return sample_rate > 0.0; }
  // Error(kConfig) naming "sample_rate", "noise_sigma" (also when σ > 0 without a sample
  // rate: the continuous path has no samples to add noise to), "transient" or
  // "reset_floor" (a floor needs a sample rate; it must be finite and >= 0), "kalman" (the
  // baselines need a sample rate), or KalmanOptions::validate's field.
  void validate() const;
};

// The number of steps t_end · rate of a sampled run (samples k = 0 .. steps), the options
// validated: Error naming the option ("x0", "t_end", "sample_rate", ...).
long sampledSteps(const SimulationOptions& options, const SamplingOptions& sampling, int n);
// The SampledEstimator's options of a sampled run: x̂(0) (empty = 0), the box and the
// supervisor of `options`, σ and the reset floor of `sampling` (the auto floor applies), a
// max_gap the fixed rate never reaches (a run never restarts).
EstimatorOptions sampledEstimatorOptions(const SimulationOptions& options, const SamplingOptions& sampling,
                                         int n);

// Needs sampling.sampled(); Error naming the option otherwise (see validate()).
SimulationResult simulateSampled(const ObserverConfig& config, const SimulationOptions& options,
                                 const SamplingOptions& sampling);

}  // namespace reset_uio
