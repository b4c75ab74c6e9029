#include "reset_uio/core/evaluation/observer_design.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/common/number_text.h"
#include "reset_uio/core/design/discrete_uio_design.h"

namespace reset_uio {

void DesignOptions::validate(int n) const {
  lmi.options.validate();
  monte_carlo.validate(n);
  if (needsSampling(criterion) && !monte_carlo.sampling.sampled())
    throw Error(ErrorKind::kConfig, "criterion",
                "'" + toString(criterion) + "' ranks by the sampled, noisy Monte Carlo: declare sample_rate "
                "(and noise_sigma) in the plant file or pass --sample-rate");
  if (!(reset_penalty >= 0.0) || !std::isfinite(reset_penalty))
    throw Error(ErrorKind::kConfig, "reset_penalty", "must be a finite number >= 0");
}

ObserverConfig observerConfigFor(const LinearSystem& plant, const CuioDesign& cuio,
                                 const LmiSolution& s) {
  ObserverConfig config;
  config.plant = plant;
  config.cuio = cuio;
  config.reset = {s.P, s.F, s.A_R, s.point.lambda_f, s.point.lambda_j, s.point.tau_j, s.t};
  config.H = s.H;  // = jumpMatrixH(A_R, M), (error-dynamic)
  return config;
}

ObserverConfig observerConfigFor(const PlantConfig& plant, const CuioDesign& cuio, const LmiSolution& s) {
  ObserverConfig config = observerConfigFor(plant.sys, cuio, s);
  config.domain = plant.domain;
  if (plant.domain == DesignDomain::kDiscrete) {  // the rate and jitter the certificate is for
    config.sample_rate = plant.sample_rate;
    config.sample_jitter = plant.sample_jitter;
  }
  return config;
}

namespace {

// The C-UIO of the plant file's domain: (UIO-Cond) or, sampled, (UIO-Cond_d) at 1/sample_rate.
CuioDesign designPlantCuio(const PlantConfig& plant) {
  if (plant.domain == DesignDomain::kContinuous) return designCuio(plant.sys, plant.Y, plant.gain);
  return designDiscreteCuio(plant.sys, plant.period(), plant.Y, plant.discrete_gain);
}

// Theorem 1's data in the design's domain: the discrete flow at every certified period.
Theorem1Data theorem1DataFor(const PlantConfig& plant, const CuioDesign& cuio) {
  if (plant.domain == DesignDomain::kContinuous) return {cuio.N, cuio.M, cuio.E, plant.sys.C};
  return discreteTheorem1Data(plant.sys, cuio, plant.period(), plant.sample_jitter);
}

// A discrete point is certified for every period of ± sample_jitter only where the jitter
// cover holds between the SDP's periods (what check verifies): the others are not feasible.
void requireJitterCover(const PlantConfig& plant, const CuioDesign& cuio, std::vector<LmiSolution>& grid) {
  if (plant.domain == DesignDomain::kContinuous || plant.sample_jitter == 0.0) return;
  for (LmiSolution& s : grid) {
    if (!s.feasible) continue;
    const JitterCertificate j =
        jitterCover(plant.sys, cuio, plant.period(), plant.sample_jitter, s.P, s.F, s.point.lambda_f);
    if (j.covered) continue;
    s.feasible = false;
    s.reason = "LMI-stab1_d not covered between the certified periods (gap bound " + formatShort(j.worst_gap) + ")";
  }
}

// A discrete design is ranked on samples at its own rate (the exact path has no sample instants).
void requireSamplingOfDomain(const PlantConfig& plant, const SamplingOptions& sampling) {
  if (plant.domain == DesignDomain::kContinuous) return;
  if (!sampling.sampled() || std::abs(sampling.sample_rate - plant.sample_rate) > 1e-9 * plant.sample_rate)
    throw Error(ErrorKind::kConfig, "sample_rate",
                "the discrete design at " + formatShort(plant.sample_rate) +
                    " Hz is ranked by the sampled Monte Carlo at that rate, got " +
                    (sampling.sampled() ? formatShort(sampling.sample_rate) + " Hz" : std::string("the exact path")));
}

// Grid points whose SDP margin passed but whose P is nearly singular (not certified,
// lmi_design.h): one warning with their count and the worst conditioning.
void warnSingularP(const std::vector<LmiSolution>& grid, double margin, std::vector<std::string>& warnings) {
  size_t singular = 0;
  double worst = 1.0;
  for (const LmiSolution& s : grid)
    if (!s.feasible && s.t > margin && s.P.size() && s.margins.min() > 0.0 &&
        !(s.margins.p_ratio >= kMinPConditionRatio)) {
      ++singular;
      worst = std::min(worst, s.margins.p_ratio);
    }
  if (singular > 0)
    warnings.push_back(std::to_string(singular) +
                       " grid point(s) with margin t > lmi/margin not certified: P nearly singular "
                       "(smallest lambda_min(P)/lambda_max(P) = " + formatShort(worst) + " < " +
                       formatShort(kMinPConditionRatio) + ")");
}

void requireUsableGrid(const DesignResult& r) {
  if (r.feasible.empty())
    throw Error(ErrorKind::kInfeasible, "lmi/grid",
                "no grid point satisfies Theorem 1 (best margin " + formatFixed(r.best_margin, 9) +
                    "); try smaller lambda_f, larger lambda_j or other tau_j");
  if (r.indefinite == 0)
    throw Error(ErrorKind::kInfeasible, "lmi/grid",
                std::to_string(r.feasible.size()) +
                    " feasible points, but none with F indefinite (no jump sector); widen the grid");
  if (r.rankable == 0)
    throw Error(ErrorKind::kInfeasible, "lmi/grid",
                "LMI-stab3 fails at all " + std::to_string(r.indefinite) +
                    " feasible points with F indefinite (check would reject them); try another lmi/objective");
}

// Ranked: F indefinite (a jump sector) and LMI-stab3 holds or is marginal, i.e. what
// `ruio_design check` accepts: design never writes an observer that check rejects.
bool rankable(const LmiSolution& s) { return s.f_indefinite && s.stab3.acceptable(); }

// Which solution of the LMIs was written (lmi_sdp.h), with the quantity it optimises.
std::string lmiObjectiveNote(const LmiSolution& s, const LmiOptions& o) {
  const std::string name = toString(o.objective);
  if (o.objective == LmiObjective::kMaxMargin) return name;
  const char* quantity = o.objective == LmiObjective::kMaxSector ? "trace F" : "||PH||2";
  const std::string value = std::string(quantity) + " = " + formatShort(s.objective_value);
  if (!s.objective_applied)
    return name + " not applied (max-margin solution kept, t* = " + formatShort(s.t_max) + "), " + value;
  return name + ", " + value + ", t >= " + formatShort(o.objective_theta) + " t* (t* = " +
         formatShort(s.t_max) + ")";
}

// The design summary that observer.yaml carries in notes: (margins, LMI-stab3, ranking).
void writeNotes(const DesignResult& r, const DesignOptions& o, ObserverConfig& out) {
  const DesignCandidate& best = r.best();
  const LmiSolution& s = best.lmi;
  const MonteCarloSummary& mc = best.mc;
  auto& notes = out.notes;
  notes["feasible_points"] = std::to_string(r.feasible.size()) + " of " + std::to_string(r.grid_points) +
                             " (" + std::to_string(r.indefinite) + " with F indefinite)";
  notes["lmi_margins"] = "t = " + formatFixed(s.t, 6) + ", LMI-stab1 " + formatFixed(s.margins.lmi1, 6) +
                         ", LMI-stab2 " + formatFixed(s.margins.lmi2, 6) + ", min eig P " +
                         formatFixed(s.margins.p, 6) + " (trace P = 1), lambda_min/lambda_max(P) " +
                         formatShort(s.margins.p_ratio);
  notes["lmi_objective"] = lmiObjectiveNote(s, o.lmi.options);
  for (size_t i = 0; i < r.warnings.size(); ++i) notes["warning_" + std::to_string(i + 1)] = r.warnings[i];
  notes["lmi_stab3"] = std::string(s.stab3.verdict()) + ", tau_w = " + std::to_string(s.stab3.tau_w) +
                       ", lambda_min = " + std::to_string(s.stab3.lambda_min);
  notes["sector_share"] = formatFixed(100.0 * s.sector_share, 1) + " % of the unit sphere";
  notes["ranking"] = "criterion " + toString(o.criterion) +
                     (o.criterion == RankCriterion::kResetRate ? " (reset_penalty " + formatRoundTrip(o.reset_penalty) + ")" : "") +
                     ", law " +
                     std::to_string(static_cast<int>(o.monte_carlo.supervisor.law)) + ", " +
                     std::to_string(o.monte_carlo.trials) + " trials, seed " +
                     std::to_string(o.monte_carlo.seed);
  notes["monte_carlo"] = "||e||2 improved > 1 %: " + formatFixed(mc.l2_improved_share, 1) +
                         " %, T_s improved > 1 %: " + formatFixed(mc.ts_improved_share, 1) +
                         " %, both: " + formatFixed(mc.both_improved_share, 1) + " %, avg ||e||2 " +
                         formatFixed(mc.avg_l2_improvement, 2) + " %, avg T_s " +
                         formatFixed(mc.avg_ts_improvement, 2) + " %, worse: " +
                         formatFixed(mc.worse_share, 1) + " %";
  if (o.monte_carlo.sampling.sampled()) {  // top-level keys, read back by parseSamplingKeys
    out.sample_rate = o.monte_carlo.sampling.sample_rate;
    out.noise_sigma = o.monte_carlo.sampling.noise_sigma;
    notes["monte_carlo_sampled"] =
        "transient ||e||2 (0-" + formatShort(o.monte_carlo.sampling.transient) + " s) " +
        formatShort(mc.avg_transient_l2_baseline) + " -> " + formatShort(mc.avg_transient_l2_reset) + " (" +
        formatFixed(mc.avg_transient_l2_improvement, 1) + " %), steady RMS " +
        formatShort(mc.avg_steady_rms_baseline) + " -> " + formatShort(mc.avg_steady_rms_reset) + " (ratio " +
        formatFixed(mc.steadyRmsRatio(), 3) + "), resets " + formatShort(mc.avg_resets) + " per run (" +
        formatShort(mc.resets_per_second) + " /s), C-UIO -> R-UIO";
  }
}

}  // namespace

DesignResult designObserver(const PlantConfig& plant, const DesignOptions& options,
                            const DesignProgress& progress) {
  options.validate(plant.sys.n());  // bad options fail before the first SDP
  DesignResult r;
  requireSamplingOfDomain(plant, options.monte_carlo.sampling);
  r.cuio = designPlantCuio(plant);  // (UIO-Cond) or (UIO-Cond_d)
  r.warnings = r.cuio.warnings;

  const Theorem1Data data = theorem1DataFor(plant, r.cuio);
  std::vector<LmiSolution> grid = solveGrid(data, options.lmi.grid, options.lmi.options, progress.grid);
  requireJitterCover(plant, r.cuio, grid);
  r.grid_points = grid.size();
  r.best_margin = -1e300;
  for (const LmiSolution& s : grid) {
    r.best_margin = std::max(r.best_margin, s.t);
    r.grid.push_back({s.point, s.t, s.feasible, s.feasible && s.f_indefinite, s.implied});
    if (!s.feasible) continue;
    r.feasible.push_back({s, false, {}});
    r.indefinite += s.f_indefinite;
    r.rankable += rankable(s);
  }
  warnSingularP(grid, options.lmi.options.margin, r.warnings);
  if (r.rankable < r.indefinite)
    r.warnings.push_back(std::to_string(r.indefinite - r.rankable) +
                         " feasible point(s) with F indefinite not ranked: LMI-stab3 fails there (check rejects them)");
  if (progress.grid_done) progress.grid_done(r);
  requireUsableGrid(r);

  // Theorem 1 only certifies convergence; the Monte Carlo against the C-UIO picks the point.
  size_t ranked = 0;
  r.chosen = r.feasible.size();
  for (size_t i = 0; i < r.feasible.size(); ++i) {
    DesignCandidate& c = r.feasible[i];
    if (!rankable(c.lmi)) continue;
    std::vector<RunComparison> runs;  // kept for the best so far only (the report's histograms)
    c.mc = runMonteCarlo(observerConfigFor(plant, r.cuio, c.lmi), options.monte_carlo, {}, &runs);
    c.ranked = true;
    if (r.chosen == r.feasible.size() ||
        ranksBetter(c.mc, r.feasible[r.chosen].mc, options.criterion, options.reset_penalty)) {
      r.chosen = i;
      r.chosen_runs = std::move(runs);
    }
    if (progress.ranking) progress.ranking(++ranked, r.rankable);
  }
  r.observer = observerConfigFor(plant, r.cuio, r.best().lmi);
  writeNotes(r, options, r.observer);
  return r;
}

void chooseDesign(const PlantConfig& plant, const DesignOptions& options, size_t chosen, DesignResult* r) {
  if (chosen >= r->feasible.size() || !r->feasible[chosen].ranked)
    throw Error(ErrorKind::kConfig, "chosen", "not a ranked point of the design");
  r->chosen = chosen;
  r->chosen_runs.clear();
  r->observer = observerConfigFor(plant, r->cuio, r->best().lmi);
  r->feasible[chosen].mc = runMonteCarlo(r->observer, options.monte_carlo, {}, &r->chosen_runs);
  writeNotes(*r, options, r->observer);
}

}  // namespace reset_uio
