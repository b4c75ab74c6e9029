#pragma once
// The CSV of one recorded run (doc/design.md, "CSV files"), as `simulate --csv` and the design
// report's noisy run write it: per step t, x_1..x_n, x_hat_1.., x_hat_baseline_1.., e_1..,
// V_1..V_Nv, s_1..s_Nv, the vertex errors e_v<j>_<i> (vertex j, component i; 1-based) and,
// when the sampled run had the Kalman baselines, x_hat_kf_*, x_hat_gdm_*, v_hat_gdm_*; on the
// exact path the certified intervals x_lower_*, x_upper_*, x_lower_baseline_*, x_upper_baseline_*;
// a reset is two rows with the same t (before and after the jump). scripts/plot_run.py reads it.
#include <string>

#include "reset_uio/core/simulation/simulator.h"

namespace reset_uio::tools {

// Error(kIo, path) naming `what` (e.g. "--csv") when the file cannot be written.
void writeTrajectoryCsv(const std::string& path, const SimulationResult& r, const std::string& what);

}  // namespace reset_uio::tools
