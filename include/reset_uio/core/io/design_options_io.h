#pragma once
// The plant file's design sections, read from YAML into the typed options the design
// pipeline takes (observer_design.h carries no YAML). Every error names the key.
//   lmi: {margin: 1e-6, sector_samples: 20000, objective: max_margin, objective_theta: 0.1,
//         grid: {lambda_f: [0.1, 1.1] | {start: 0.1, step: 1, count: 10}, lambda_j: ..., tau_j: ...}}
//        (all optional; errors name the key, lmi/grid/lambda_j ...; an axis with no point is an error)
//   monte_carlo: {trials: 1000, seed: 1, initial_state_box: {lower: [...], upper: [...]},
//        half_width: 5, uncertain: [2] (1-based state numbers), t_end: 20, dt: 0.05,
//        x_hat0: [0, ..] (default 0) | from_output, slab_k: 3}   (all optional)
//   sample_rate: Hz, noise_sigma: std (units of y)   (top level, optional)
// Both sections are only in plant files, so their unknown keys are always refused.
#include <yaml-cpp/yaml.h>

#include "reset_uio/core/design/lmi_design.h"
#include "reset_uio/core/evaluation/monte_carlo.h"
#include "reset_uio/core/evaluation/observer_design.h"
#include "reset_uio/core/simulation/sampled_simulation.h"

namespace reset_uio {

LmiSection parseLmiSection(const YAML::Node& plant_root);

MonteCarloOptions parseMonteCarloSection(const YAML::Node& plant_root, const Matrix& C);

// The optional top-level keys `noise_sigma` (std, units of y) and `sample_rate` (Hz) of a
// plant or observer YAML (or, without them, of its notes: design writes them there);
// absent keys keep the defaults (continuous, no noise). Error naming the key if bad.
SamplingOptions parseSamplingKeys(const YAML::Node& root);

// The plant file's lmi: and monte_carlo: sections and its sample_rate / noise_sigma keys
// (C: the plant's, for the default uncertain states); criterion steady_rms when the plant
// declares noise (sample_rate and noise_sigma > 0: a design for real data must not lose to
// the C-UIO once the transient is over), else both.
DesignOptions parseDesignOptions(const YAML::Node& plant_root, const Matrix& C);

}  // namespace reset_uio
