#pragma once
// The design pipeline of `ruio_design design`, as one core function a test can call:
//   1. the C-UIO of (UIO-Cond) from the plant's uio: section (uio_design.h), or with
//      uio/domain: discrete the discrete UIO (UIO-Cond_d) at the plant's sample_rate
//      (discrete_uio_design.h);
//   2. Theorem 1 (τ_f = 1) at every point of the (λ_f, λ_j, τ_j) grid (lmi_design.h): for a
//      discrete design (LMI-stab1_d) at the periods of ± uio/sample_jitter, one common P, F;
//   3. the feasible points with F indefinite (a jump sector exists) ranked by the Monte
//      Carlo comparison with the C-UIO (monte_carlo.h) under a RankCriterion;
//   4. the best as an ObserverConfig (its notes carry the margins, LMI-stab3 verdict and
//      Monte Carlo summary written to observer.yaml).
// A discrete design needs the sampled Monte Carlo at its own rate: Error(kConfig, "sample_rate").
// No grid point feasible, or none with F indefinite: Error(kInfeasible, "lmi/grid"), after
// the stages' callbacks have seen the grid (so a caller can still report it).
#include <functional>
#include <string>
#include <vector>

#include "reset_uio/core/design/lmi_design.h"
#include "reset_uio/core/evaluation/monte_carlo.h"
#include "reset_uio/core/observer/observer_config.h"
#include "reset_uio/core/design/uio_design.h"

namespace reset_uio {

// Typed: parseDesignOptions (design_options_io.h) reads them from the plant file.
struct DesignOptions {
  LmiSection lmi;                 // grid and LMI options (lmi/jobs: processes for the grid)
  MonteCarloOptions monte_carlo;  // trials, seed, supervisor law, ... (jobs: processes)
  RankCriterion criterion = RankCriterion::kBoth;
  double reset_penalty = kDefaultResetPenalty;  // RankCriterion::kResetRate's price of a reset/s
  // Error(kConfig) naming "criterion" (a noisy criterion without the sampled Monte Carlo) or
  // "reset_penalty" (negative or not finite); the sections validate their own options.
  void validate(int n) const;
};

// One feasible grid point and, when F is indefinite, its Monte Carlo ranking.
struct DesignCandidate {
  LmiSolution lmi;
  bool ranked = false;
  MonteCarloSummary mc;
};

// Every grid point's verdict, for the report's map (the matrices stay in `feasible`).
struct DesignGridPoint {
  LmiGridPoint point;
  double t = 0.0;             // the SDP margin
  bool feasible = false;
  bool f_indefinite = false;  // of a feasible point only (false otherwise)
  bool implied = false;       // not solved: a smaller lambda_f failed (lmi_design.h)
};

struct DesignResult {
  CuioDesign cuio;
  size_t grid_points = 0;
  std::vector<DesignGridPoint> grid;      // every point, in grid order
  double best_margin = 0.0;               // the largest SDP margin t over the grid
  std::vector<DesignCandidate> feasible;  // in grid order
  size_t indefinite = 0;                  // feasible points with F indefinite
  size_t rankable = 0;                    // of those, LMI-stab3 acceptable: the ranked ones
  size_t chosen = 0;                      // index into feasible
  std::vector<RunComparison> chosen_runs; // the chosen point's Monte Carlo trials, in order
  std::vector<std::string> warnings;      // the C-UIO's and the grid's numerical concerns
  ObserverConfig observer;                // the chosen design
  const DesignCandidate& best() const { return feasible[chosen]; }
};

// Progress per stage, each called from the calling thread:
//   grid(done, total) while the LMIs are solved; grid_done(result) once, with grid_points,
//   best_margin, feasible, indefinite and warnings filled (before an infeasible error);
//   ranking(done, total) per ranked point.
struct DesignProgress {
  std::function<void(size_t done, size_t total)> grid;
  std::function<void(const DesignResult& partial)> grid_done;
  std::function<void(size_t done, size_t total)> ranking;
};

DesignResult designObserver(const PlantConfig& plant, const DesignOptions& options,
                            const DesignProgress& progress = {});

// Makes feasible[chosen] the design (a caller that ranks designs itself, gain_design.h):
// its Monte Carlo runs again for chosen_runs (same trials and seeds, so the same summary),
// then the observer and its notes. Error(kConfig, "chosen") unless it is a ranked point.
void chooseDesign(const PlantConfig& plant, const DesignOptions& options, size_t chosen, DesignResult* result);

// The R-UIO of one grid solution on the plant: (P, F, A_R, λ's, t) and H from the solution.
ObserverConfig observerConfigFor(const LinearSystem& plant, const CuioDesign& cuio,
                                 const LmiSolution& solution);
// ... in the plant file's domain: a discrete design also carries its sample_rate and jitter.
ObserverConfig observerConfigFor(const PlantConfig& plant, const CuioDesign& cuio, const LmiSolution& solution);

}  // namespace reset_uio
