#pragma once
// Monte Carlo summaries of ruio_design (design, evaluate) as JSON and as the rows of
// Table performance-index-percent. All shares and improvements are in percent.
#include <nlohmann/json.hpp>
#include <ostream>

#include "reset_uio/core/evaluation/monte_carlo.h"

namespace reset_uio::tools {

// {"law","avg_l2_improvement","avg_ts_improvement","l2_bands":[5],"ts_bands":[5],
//  "worse_share", ... extra fields (shares, averages of the raw indices, resets)}
nlohmann::json toJson(const MonteCarloSummary& s);
// The sampled, noisy Monte Carlo's keys of toJson (transient, steady RMS, resets/s); {} for
// a continuous one. design's per-candidate JSON carries them too.
nlohmann::json sampledJson(const MonteCarloSummary& s);

// Header and one row per law in the layout of Table performance-index-percent.
void printPerformanceHeader(std::ostream& out);
void printPerformanceRow(std::ostream& out, const MonteCarloSummary& s);

}  // namespace reset_uio::tools
