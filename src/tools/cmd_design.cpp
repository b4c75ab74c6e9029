// ruio_design design PLANT.yaml -o OBSERVER.yaml: C-UIO (UIO-Cond), Theorem 1 on the
// (λ_f, λ_j, τ_j) grid (lmi_design.h), Monte Carlo ranking of the feasible points with F
// indefinite (monte_carlo.h), the best written to the observer file.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli_args.h"
#include "command.h"
#include "monte_carlo_output.h"
#include "output_format.h"
#include "progress_bar.h"
#include "reset_uio/core/config_io.h"
#include "reset_uio/core/errors.h"
#include "reset_uio/core/lmi_design.h"
#include "reset_uio/core/monte_carlo.h"
#include "reset_uio/core/reset_observer.h"

namespace reset_uio::tools {
namespace {

const char* kUsage =
    "usage: ruio_design design PLANT.yaml -o OBSERVER.yaml [--report=FILE.md] [--trials=N]\n"
    "                          [--seed=S] [--law=L] [--criterion=C] [--jobs=J] [--json] [--quiet]\n\n"
    "1. C-UIO of (UIO-Cond) from the plant's uio: section.\n"
    "2. Theorem 1 (tau_f = 1) on CSDP at every grid point (plant.yaml lmi: grid:, default\n"
    "   lambda_f = 0.1 + i, lambda_j = 0.1 + 0.1 i, tau_j = 1..10): margin t maximised with\n"
    "   trace P = 1; feasible when t > lmi: margin (default 1e-6) and the eigenvalue re-check holds.\n"
    "3. Monte Carlo (plant.yaml monte_carlo:, default 1000 trials, seed 1) of every feasible\n"
    "   point with F indefinite, reset law L (default 1); ranked by C (default 'both': share of\n"
    "   runs improving ||e||2 and T_s by > 1 %, ties by the average ||e||2 improvement; also\n"
    "   l2_share, avg_l2, avg_ts).\n"
    "4. The best is written to OBSERVER.yaml (atomically) with its lambda's, margins, LMI-stab3\n"
    "   verdict and Monte Carlo summary; the feasible-point table goes to stdout (--json: the\n"
    "   JSON of README), the Markdown report to --report. Progress on stderr (--quiet: none).\n"
    "Exit codes: 0 ok, 2 bad arguments, 3 bad model or no usable grid point, 4 I/O error.\n";

struct Candidate {
  LmiSolution lmi;
  bool ranked = false;
  MonteCarloSummary mc;
};

nlohmann::json candidateJson(const Candidate& c) {
  nlohmann::json j;
  j["lambda_f"] = c.lmi.point.lambda_f;
  j["lambda_j"] = c.lmi.point.lambda_j;
  j["tau_j"] = c.lmi.point.tau_j;
  j["margin"] = c.lmi.t;
  j["f_indefinite"] = c.lmi.f_indefinite;
  j["stab3"] = c.lmi.stab3.verdict();
  j["tau_w"] = c.lmi.stab3.tau_w;
  j["stab3_lambda_min"] = c.lmi.stab3.lambda_min;
  j["sector_share"] = c.lmi.sector_share;
  j["l2_improved_share"] = c.ranked ? nlohmann::json(c.mc.l2_improved_share) : nlohmann::json();
  j["ts_improved_share"] = c.ranked ? nlohmann::json(c.mc.ts_improved_share) : nlohmann::json();
  j["both_improved_share"] = c.ranked ? nlohmann::json(c.mc.both_improved_share) : nlohmann::json();
  j["avg_l2_improvement"] = c.ranked ? nlohmann::json(c.mc.avg_l2_improvement) : nlohmann::json();
  return j;
}

std::string fmtSci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", v);
  return buf;
}

std::string fmt(double v, int decimals) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << v;
  return s.str();
}

// Table feas-sol, one row per feasible point (the paper prints one column per point).
void printTable(std::ostream& out, const std::vector<Candidate>& cands, size_t chosen, bool markdown) {
  const char* sep = markdown ? " | " : "  ";
  if (markdown)
    out << "| # | lambda_f | lambda_j | tau_j | margin t | F indefinite | LMI-stab3 | sector % | "
           "||e||2 > 1 % | T_s > 1 % | both > 1 % | avg ||e||2 % |\n|"
        << std::string("---|") + "---|---|---|---|---|---|---|---|---|---|---|" << "\n";
  else
    out << "  #  lambda_f  lambda_j  tau_j  margin_t  F_indef  stab3     sector%  l2>1%  Ts>1%  "
           "both>1%  avg_l2%\n";
  for (size_t i = 0; i < cands.size(); ++i) {
    const Candidate& c = cands[i];
    std::ostringstream row;
    if (markdown) row << "| ";
    row << (i == chosen ? "*" : " ") << (i + 1) << sep << fmt(c.lmi.point.lambda_f, 1) << sep
        << fmt(c.lmi.point.lambda_j, 1) << sep << fmt(c.lmi.point.tau_j, 1) << sep
        << fmt(c.lmi.t, 4) << sep << (c.lmi.f_indefinite ? "yes" : "no ") << sep
        << c.lmi.stab3.verdict() << sep << fmt(100.0 * c.lmi.sector_share, 1);
    if (c.ranked)
      row << sep << fmt(c.mc.l2_improved_share, 1) << sep << fmt(c.mc.ts_improved_share, 1) << sep
          << fmt(c.mc.both_improved_share, 1) << sep << fmt(c.mc.avg_l2_improvement, 2);
    else
      row << sep << "-" << sep << "-" << sep << "-" << sep << "-";
    if (markdown) row << " |";
    out << row.str() << "\n";
  }
}

int run(const std::vector<std::string>& args) {
  const CliArgs cli(args, {"output", "report", "trials", "seed", "law", "criterion", "jobs"},
                    {"json", "quiet"});
  const std::string plant_path = cli.positional(0, "PLANT.yaml");
  if (!cli.has("output")) throw UsageError("missing -o OBSERVER.yaml");
  const std::string out_path = cli.get("output", "");
  const bool quiet = cli.has("quiet");

  const PlantConfig plant = loadPlantConfig(plant_path);
  const CuioDesign cuio = designCuio(plant.sys, plant.Y, plant.gain);
  LmiSection lmi = parseLmiSection(plant.root);
  MonteCarloOptions mc = parseMonteCarloSection(plant.root, plant.sys.C);
  const long jobs = cli.getInt("jobs", 2);
  if (jobs < 1 || jobs > 64) throw Error(ErrorKind::kConfig, "--jobs", "must be in 1..64");
  lmi.options.jobs = static_cast<int>(jobs);
  mc.jobs = static_cast<int>(jobs);
  mc.trials = static_cast<int>(cli.getInt("trials", mc.trials));
  if (mc.trials < 1) throw Error(ErrorKind::kConfig, "--trials", "must be >= 1");
  const long seed = cli.getInt("seed", static_cast<long>(mc.seed));
  if (seed < 0) throw Error(ErrorKind::kConfig, "--seed", "must be >= 0");
  mc.seed = static_cast<std::uint64_t>(seed);
  const long law = cli.getInt("law", static_cast<long>(mc.supervisor.law));
  if (law < 1 || law > 4) throw Error(ErrorKind::kConfig, "--law", "must be 1, 2, 3 or 4");
  mc.supervisor.law = resetLawFromInt(static_cast<int>(law));
  const RankCriterion criterion = rankCriterionFromString(cli.get("criterion", "both"));

  const Theorem1Data data{cuio.N, cuio.M, cuio.E, plant.sys.C};
  ProgressBar grid_bar("LMI grid (" + std::to_string(lmi.grid.size()) + " points)", quiet);
  const std::vector<LmiSolution> grid = solveGrid(data, lmi.grid, lmi.options, [&](size_t d, size_t t) {
    grid_bar.update(d, t);
  });
  std::vector<Candidate> cands;
  for (const LmiSolution& s : grid)
    if (s.feasible) cands.push_back({s, false, {}});
  // Numerical concerns, on stderr and in --json "warnings": the C-UIO's, and grid points
  // whose SDP margin passed but whose P is nearly singular (not certified, see lmi_design.h).
  std::vector<std::string> warnings = cuio.warnings;
  {
    size_t singular = 0;
    double worst = 1.0;
    for (const LmiSolution& s : grid)
      if (!s.feasible && s.t > lmi.options.margin && s.P.size() && s.margins.min() > 0.0 &&
          !(s.margins.p_ratio >= kMinPConditionRatio)) {
        ++singular;
        worst = std::min(worst, s.margins.p_ratio);
      }
    if (singular > 0)
      warnings.push_back(std::to_string(singular) +
                         " grid point(s) with margin t > lmi/margin not certified: P nearly singular "
                         "(smallest lambda_min(P)/lambda_max(P) = " + fmtSci(worst) + " < " +
                         fmtSci(kMinPConditionRatio) + ")");
  }
  for (const std::string& w : warnings) std::cerr << "ruio_design design: warning: " << w << "\n";
  size_t indefinite = 0;
  for (const Candidate& c : cands) indefinite += c.lmi.f_indefinite;
  grid_bar.finish(std::to_string(cands.size()) + " feasible, " + std::to_string(indefinite) +
                  " with F indefinite");
  if (cands.empty())
    throw Error(ErrorKind::kInfeasible, "lmi/grid",
                "no grid point satisfies Theorem 1 (best margin " +
                    [&] {
                      double best = -1e300;
                      for (const auto& s : grid) best = std::max(best, s.t);
                      return fmt(best, 9);
                    }() +
                    "); try smaller lambda_f, larger lambda_j or other tau_j");
  if (indefinite == 0)
    throw Error(ErrorKind::kInfeasible, "lmi/grid",
                std::to_string(cands.size()) +
                    " feasible points, but none with F indefinite (no jump sector); widen the grid");

  ProgressBar mc_bar("Monte Carlo ranking (" + std::to_string(indefinite) + " points x " +
                         std::to_string(mc.trials) + " trials)", quiet);
  size_t ranked = 0;
  size_t chosen = cands.size();
  for (size_t i = 0; i < cands.size(); ++i) {
    Candidate& c = cands[i];
    if (!c.lmi.f_indefinite) continue;
    ObserverConfig cfg;
    cfg.plant = plant.sys;
    cfg.cuio = cuio;
    cfg.reset = {c.lmi.P, c.lmi.F, c.lmi.A_R, c.lmi.point.lambda_f, c.lmi.point.lambda_j,
                 c.lmi.point.tau_j, c.lmi.t};
    cfg.H = c.lmi.H;
    c.mc = runMonteCarlo(cfg, mc);
    c.ranked = true;
    if (chosen == cands.size() || ranksBetter(c.mc, cands[chosen].mc, criterion)) chosen = i;
    mc_bar.update(++ranked, indefinite);
  }
  mc_bar.finish();
  const Candidate& best = cands[chosen];

  ObserverConfig out;
  out.plant = plant.sys;
  out.cuio = cuio;
  out.reset = {best.lmi.P, best.lmi.F, best.lmi.A_R, best.lmi.point.lambda_f,
               best.lmi.point.lambda_j, best.lmi.point.tau_j, best.lmi.t};
  out.H = jumpMatrixH(best.lmi.A_R, cuio.M);
  auto& notes = out.notes;
  notes["source"] = "ruio_design design " + plant_path;
  notes["feasible_points"] = std::to_string(cands.size()) + " of " + std::to_string(grid.size()) +
                             " (" + std::to_string(indefinite) + " with F indefinite)";
  notes["lmi_margins"] = "t = " + fmt(best.lmi.t, 6) + ", LMI-stab1 " + fmt(best.lmi.margins.lmi1, 6) +
                         ", LMI-stab2 " + fmt(best.lmi.margins.lmi2, 6) + ", min eig P " +
                         fmt(best.lmi.margins.p, 6) + " (trace P = 1), lambda_min/lambda_max(P) " +
                         fmtSci(best.lmi.margins.p_ratio);
  for (size_t i = 0; i < warnings.size(); ++i) notes["warning_" + std::to_string(i + 1)] = warnings[i];
  notes["lmi_stab3"] = std::string(best.lmi.stab3.verdict()) + ", tau_w = " +
                       std::to_string(best.lmi.stab3.tau_w) + ", lambda_min = " +
                       std::to_string(best.lmi.stab3.lambda_min);
  notes["sector_share"] = fmt(100.0 * best.lmi.sector_share, 1) + " % of the unit sphere";
  notes["ranking"] = "criterion " + toString(criterion) + ", law " + std::to_string(law) + ", " +
                     std::to_string(mc.trials) + " trials, seed " + std::to_string(mc.seed);
  notes["monte_carlo"] = "||e||2 improved > 1 %: " + fmt(best.mc.l2_improved_share, 1) +
                         " %, T_s improved > 1 %: " + fmt(best.mc.ts_improved_share, 1) +
                         " %, both: " + fmt(best.mc.both_improved_share, 1) + " %, avg ||e||2 " +
                         fmt(best.mc.avg_l2_improvement, 2) + " %, avg T_s " +
                         fmt(best.mc.avg_ts_improvement, 2) + " %, worse: " +
                         fmt(best.mc.worse_share, 1) + " %";
  writeObserverConfig(out, out_path);

  if (cli.has("report")) {
    std::ostringstream md;
    md << "# R-UIO design report\n\nPlant: `" << plant_path << "`, observer: `" << out_path << "`.\n\n"
       << "Grid: " << grid.size() << " points, " << cands.size() << " feasible (Theorem 1, margin > "
       << lmi.options.margin << "), " << indefinite << " with F indefinite, ranked by Monte Carlo ("
       << mc.trials << " trials, seed " << mc.seed << ", law " << law << ", criterion "
       << toString(criterion) << ").\n\n";
    printTable(md, cands, chosen, true);
    md << "\n## Chosen: lambda_f = " << best.lmi.point.lambda_f << ", lambda_j = " << best.lmi.point.lambda_j
       << ", tau_j = " << best.lmi.point.tau_j << "\n\n";
    for (const auto& [k, v] : notes) md << "- " << k << ": " << v << "\n";
    md << "\n```\n";
    printMatrix(md, "P", best.lmi.P);
    printMatrix(md, "F", best.lmi.F);
    printMatrix(md, "A_R", best.lmi.A_R);
    printMatrix(md, "H", out.H);
    md << "```\n";
    writeFileAtomically(cli.get("report", ""), md.str());
  }

  if (cli.has("json")) {
    nlohmann::json j;
    j["feasible"] = nlohmann::json::array();
    for (const Candidate& c : cands) j["feasible"].push_back(candidateJson(c));
    j["chosen"] = candidateJson(best);
    j["chosen"]["monte_carlo"] = toJson(best.mc);
    j["chosen"]["output"] = out_path;
    j["grid_points"] = grid.size();
    j["warnings"] = warnings;
    std::cout << j.dump(2) << "\n";
  } else {
    printTable(std::cout, cands, chosen, false);
    std::cout << "chosen (*): lambda_f = " << best.lmi.point.lambda_f << ", lambda_j = "
              << best.lmi.point.lambda_j << ", tau_j = " << best.lmi.point.tau_j << "; "
              << notes["monte_carlo"] << "\nwritten: " << out_path << "\n";
  }
  return kOk;
}

const RegisterCommand kRegister({"design", "grid of Theorem 1 LMIs + Monte Carlo ranking -> observer.yaml",
                                 kUsage, run});

}  // namespace
}  // namespace reset_uio::tools
