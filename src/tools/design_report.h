#pragma once
// The report of `ruio_design design --report=FILE.md`: Markdown, its data and its pictures.
//   FILE.md          the grid as a map (first: it is read before the table), Table feas-sol,
//                    the chosen design, its Monte Carlo histograms and noisy run, matrices;
//   STEM_data/       grid.csv     every grid point: lambda_f, lambda_j, tau_j, margin t,
//                                 feasible, F indefinite, implied, rank under the criterion;
//                    mc_runs.csv  the chosen point's Monte Carlo trials (kept from the ranking,
//                                 so the very numbers of its summary);
//                    run.csv      one sampled noisy run of the chosen design (the columns of
//                                 simulate --csv, trajectory_csv.h);
//                    summary.json the options, the chosen point, the run's x(0), rate, sigma, V_floor;
//   STEM_map.png, STEM_mc.png, STEM_run.png, drawn by scripts/plot_design.py from STEM_data/
// (STEM = FILE without ".md"). A picture that cannot be drawn is a warning, never an error:
// the Markdown says why, and the observer file is already written.
#include <string>
#include <vector>

#include "reset_uio/core/evaluation/observer_design.h"

namespace reset_uio::tools {

struct DesignReportRequest {
  std::string path;                         // FILE.md
  std::string plant_path, observer_path;    // named in the report
  std::string table;                        // Table feas-sol in Markdown (design's table)
  bool pictures = true;                     // false: --no-pictures (the data is still written)
};

// The plotting script: $RUIO_PLOT_DESIGN if set, else plot_design.py in the source scripts/
// folder or the installed one (compile-time paths); "" if none exists. `looked` gets the
// places tried, for the warning.
std::string findPlotScript(std::string* looked = nullptr);

// Writes FILE.md, the data and (unless !pictures) the pictures. Returns the warnings (what
// is missing and why). Error(kIo, FILE.md) only when the Markdown itself cannot be written.
std::vector<std::string> writeDesignReport(const DesignReportRequest& request, const DesignResult& r,
                                           const DesignOptions& o);

}  // namespace reset_uio::tools
