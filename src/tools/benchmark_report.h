#pragma once
// The output of `ruio_design benchmark`: the short summary table (stdout, README), the JSON,
// and --report=FILE.md, the full Markdown (a table and a picture per plant) with its data
// FILE_data/cells.csv and the pictures FILE_<plant>.png drawn by scripts/plot_benchmark.py.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "reset_uio/core/evaluation/estimator_benchmark.h"

namespace reset_uio::tools {

struct BenchmarkRun {
  std::string command;                 // the command line that made it (the report's header)
  BenchmarkSuite suite;                // as run (after --trials, --plants, --quick)
  std::vector<std::string> estimators; // the columns, in order
  std::vector<BenchmarkCell> cells;
  double wall_seconds = 0.0;
};

// Per plant and σ, the means over the plant's signals of the transient ‖e‖₂ and steady RMS
// of every estimator, and the counts of cells the R-UIO wins (Markdown).
std::string benchmarkSummary(const BenchmarkRun& run);
nlohmann::json benchmarkJson(const BenchmarkRun& run);
// Writes FILE.md, FILE_data/cells.csv and (pictures) the PNGs; returns the warnings (a
// picture that could not be drawn). Error(kIo) naming the file it cannot write.
std::vector<std::string> writeBenchmarkReport(const BenchmarkRun& run, const std::string& path, bool pictures);

}  // namespace reset_uio::tools
