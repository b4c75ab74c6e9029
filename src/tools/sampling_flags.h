#pragma once
// The flags of the sampled, noisy path shared by simulate and evaluate.
// --sample-rate=HZ, --noise-sigma=S, --noise-seed=N, --transient=T, --reset-floor=V
// (default auto; 0 = off) over SamplingOptions
// (sampled_simulation.h). --u / --v: a test signal of signal_generator.h on one line,
// every entry of the vector the same scalar:
//   constant:VALUE | step:INITIAL,FINAL,TIME | sine:AMPLITUDE,FREQUENCY[,PHASE[,OFFSET]]
//   | square:AMPLITUDE,FREQUENCY[,PHASE[,OFFSET]] | random_walk:SIGMA[,SEED]
//   (seconds, Hz, rad; SEED an integer >= 0, default 1)
// A malformed value throws UsageError naming the flag (exit code 2).
#include <functional>
#include <string>

#include "cli_args.h"
#include "reset_uio/core/baselines/kalman_baselines.h"
#include "reset_uio/core/simulation/sampled_simulation.h"
#include "reset_uio/core/simulation/simulator.h"

namespace reset_uio::tools {

// A factory of fresh signals of `size` entries (a random walk restarts from its seed at
// each call); empty when the flag is absent (zero input).
// The flags over `o` (the YAML keys' values, or the defaults), validated: UsageError for a
// sample rate <= 0 or NaN, Error naming noise_sigma / transient (reported under the flag).
SamplingOptions samplingFromFlags(const CliArgs& cli, SamplingOptions o);
// The value flags above, for CliArgs.
extern const char* const kSamplingFlags[8];

// --kalman=none|augmented|gdm|both (default `fallback`) and --q-v=Q (the augmented filter's
// random-walk intensity of v, default kDefaultKalmanQv) of simulate and replay: the Kalman
// baselines (kalman_baselines.h). UsageError naming the flag on a bad value.
KalmanOptions kalmanFromFlags(const CliArgs& cli, KalmanMode fallback);
extern const char* const kKalmanFlags[2];

std::function<SignalFn()> signalFromFlag(const std::string& text, const std::string& flag, int size);

}  // namespace reset_uio::tools
