#include "monte_carlo_output.h"

#include <cstdio>

namespace reset_uio::tools {

nlohmann::json sampledJson(const MonteCarloSummary& s) {
  nlohmann::json j = nlohmann::json::object();
  if (!s.sampled) return j;
  j["avg_transient_l2_baseline"] = s.avg_transient_l2_baseline;
  j["avg_transient_l2_reset"] = s.avg_transient_l2_reset;
  j["avg_steady_rms_baseline"] = s.avg_steady_rms_baseline;
  j["avg_steady_rms_reset"] = s.avg_steady_rms_reset;
  j["avg_transient_l2_improvement"] = s.avg_transient_l2_improvement;
  j["steady_rms_ratio"] = s.steadyRmsRatio();
  j["resets_per_second"] = s.resets_per_second;
  return j;
}

nlohmann::json toJson(const MonteCarloSummary& s) {
  nlohmann::json j;
  j["law"] = static_cast<int>(s.law);
  j["trials"] = s.trials;
  j["avg_l2_improvement"] = s.avg_l2_improvement;
  j["avg_ts_improvement"] = s.avg_ts_improvement;
  j["l2_bands"] = std::vector<double>(s.l2_bands.begin(), s.l2_bands.end());
  j["ts_bands"] = std::vector<double>(s.ts_bands.begin(), s.ts_bands.end());
  j["worse_share"] = s.worse_share;
  j["l2_worse_share"] = s.l2_worse_share;
  j["ts_worse_share"] = s.ts_worse_share;
  j["l2_improved_share"] = s.l2_improved_share;
  j["ts_improved_share"] = s.ts_improved_share;
  j["both_improved_share"] = s.both_improved_share;
  j["avg_l2_baseline"] = s.avg_l2_baseline;
  j["avg_l2_reset"] = s.avg_l2_reset;
  j["avg_ts_baseline"] = s.avg_ts_baseline;
  j["avg_ts_reset"] = s.avg_ts_reset;
  j["avg_resets"] = s.avg_resets;
  j.update(sampledJson(s));  // appended keys; the continuous summary's JSON is unchanged
  if (s.kalman) {
    j["avg_transient_l2_kalman"] = s.avg_transient_l2_kalman;
    j["avg_steady_rms_kalman"] = s.avg_steady_rms_kalman;
  }
  if (s.gdm) {
    j["avg_transient_l2_gdm"] = s.avg_transient_l2_gdm;
    j["avg_steady_rms_gdm"] = s.avg_steady_rms_gdm;
  }
  return j;
}

void printPerformanceHeader(std::ostream& out) {
  out << "law |  ||e||2 bands 0-20 20-40 40-60 60-80 80-100 % |  T_s bands 0-20 20-40 40-60 "
         "60-80 80-100 % | avg ||e||2 % | avg T_s % | worse % (||e||2, T_s)\n";
}

void printPerformanceRow(std::ostream& out, const MonteCarloSummary& s) {
  char line[512];
  std::snprintf(line, sizeof(line),
                "%3d | %6.1f %5.1f %5.1f %5.1f %5.1f %19s | %6.1f %5.1f %5.1f %5.1f %5.1f %17s | "
                "%11.2f | %9.2f | %5.1f (%.1f, %.1f)\n",
                static_cast<int>(s.law), s.l2_bands[0], s.l2_bands[1], s.l2_bands[2],
                s.l2_bands[3], s.l2_bands[4], "", s.ts_bands[0], s.ts_bands[1], s.ts_bands[2],
                s.ts_bands[3], s.ts_bands[4], "", s.avg_l2_improvement, s.avg_ts_improvement,
                s.worse_share, s.l2_worse_share, s.ts_worse_share);
  out << line;
}

}  // namespace reset_uio::tools
