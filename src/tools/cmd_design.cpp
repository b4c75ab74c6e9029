// ruio_design design PLANT.yaml -o OBSERVER.yaml: C-UIO (UIO-Cond), Theorem 1 on the
// (λ_f, λ_j, τ_j) grid (lmi_design.h), Monte Carlo ranking of the feasible points with F
// indefinite (monte_carlo.h), the best written to the observer file.
#include <cstdlib>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include "cli_args.h"
#include "command.h"
#include "design_report.h"
#include "monte_carlo_output.h"
#include "output_format.h"
#include "progress_bar.h"
#include "sampling_flags.h"
#include "start_flags.h"
#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/io/design_options_io.h"
#include "reset_uio/core/common/number_text.h"
#include "reset_uio/core/evaluation/gain_design.h"
#include "reset_uio/core/evaluation/observer_design.h"

namespace reset_uio::tools {
namespace {

const char* kUsage =
    "usage: ruio_design design PLANT.yaml -o OBSERVER.yaml [--report=FILE.md [--no-pictures]]\n"
    "                          [--trials=N] [--seed=S] [--law=L] [--criterion=C] [--reset-penalty=W]\n"
    "                          [--objective=O] [--jobs=J] [--sample-rate=HZ] [--noise-sigma=S]\n"
    "                          [--noise-seed=N] [--transient=T] [--reset-floor=V] [--u=SIGNAL]\n"
    "                          [--v=SIGNAL] [--xhat0=from_output|X] [--slab-k=K]\n"
    "                          [--gain=declared|lqr|optimal|joint] [--sdp=csdp|dsdp] [--json] [--quiet]\n\n"
    "1. C-UIO of (UIO-Cond) from the plant's uio: section.\n"
    "2. Theorem 1 (tau_f = 1) on an SDP solver at every grid point (plant.yaml lmi: grid:, default\n"
    "   lambda_f = 0.1 + i, lambda_j = 0.1 + 0.1 i, tau_j = 1..10): margin t maximised with\n"
    "   trace P = 1; feasible when t > lmi: margin (default 1e-6) and the eigenvalue re-check holds.\n"
    "   --objective=O (plant.yaml lmi: objective:) picks which solution is kept: max_margin (the\n"
    "   default, the t above), max_sector (then min trace F) or min_jump (then min ||PH||2), both\n"
    "   with t >= objective_theta t* (default 0.1); see doc/design.md 'Which LMI solution'.\n"
    "   --sdp=S (or the environment's RESET_UIO_SDP) picks the solver among those built in:\n"
    "   csdp (CSDP, the default when built) or dsdp (DSDP); doc/install.md 'Solvers and platforms'.\n"
    "3. Monte Carlo (plant.yaml monte_carlo:, default 1000 trials, seed 1) of every feasible\n"
    "   point with F indefinite and LMI-stab3 holding or marginal (what check accepts), reset\n"
    "   law L (default 1); ranked by C (default 'both': share of runs improving ||e||2 and T_s\n"
    "   by > 1 %, ties by the average ||e||2 improvement; also l2_share, avg_l2, avg_ts).\n"
    "   x_hat(0) of the trials: 0 (the paper's protocol), or monte_carlo: x_hat0: from_output\n"
    "   (--xhat0=from_output): from y(0) with the honest box (evaluate --help).\n"
    "   With the plant's optional top-level keys sample_rate (Hz)\n"
    "   and noise_sigma (std, units of y), or --sample-rate / --noise-sigma, the Monte Carlo runs\n"
    "   the node's sampled, noisy path with the reset floor (auto unless --reset-floor; the other\n"
    "   sampling flags and --u/--v as in evaluate --help); both are then written to the\n"
    "   observer's notes (evaluate reads them) and the table gets the noisy columns: transient\n"
    "   ||e||2 improvement, steady RMS ratio R-UIO / C-UIO, resets per run. Noisy criteria:\n"
    "   steady_rms (default when noise is declared: the best transient ||e||2 improvement among\n"
    "   the points whose steady RMS is <= 1.02 x the C-UIO's, ties fewer resets/s) and\n"
    "   reset_rate (transient improvement % - W x resets per second, --reset-penalty=W, default 1).\n"
    "   --gain=G picks the C-UIO gain K with the reset design (doc/design_tool.md 'Gain and\n"
    "   reset design together'): declared (default, the plant's uio: gain), lqr, optimal (the\n"
    "   Ceres gain of 'ruio_design gain' at the declared noise_sigma, W0 of the trials' start)\n"
    "   or joint: the LQR gain and the Ceres gains at w = 1, 10, 100, 1000 x uio/gain weight,\n"
    "   each with its grid and Monte Carlo; all (gain, point) pairs ranked together: among the\n"
    "   R-UIOs whose steady RMS is <= 1.02 x both the declared gain's C-UIO's (the one you would\n"
    "   otherwise run) and their own C-UIO's, the lowest transient ||e||2; the notes say which\n"
    "   gain won. optimal and joint need the noisy Monte Carlo (sample_rate, noise_sigma > 0).\n"
    "4. The best is written to OBSERVER.yaml (atomically) with its lambda's, margins, LMI-stab3\n"
    "   verdict and Monte Carlo summary; the feasible-point table goes to stdout (--json: the\n"
    "   JSON of doc/design_tool.md), the Markdown report to --report. Progress on stderr (--quiet: none).\n"
    "5. --report=FILE.md also writes FILE_data/ (grid.csv, mc_runs.csv, run.csv, summary.json)\n"
    "   and, by scripts/plot_design.py (python3 + matplotlib; RUIO_PLOT_DESIGN=path overrides,\n"
    "   RUIO_PYTHON the interpreter), FILE_map.png, FILE_mc.png, FILE_run.png, linked from the\n"
    "   Markdown. A picture that fails is a warning (exit 0); --no-pictures skips them.\n"
    "Exit codes: 0 ok, 2 bad arguments, 3 bad model or no usable grid point, 4 I/O error.\n";

nlohmann::json candidateJson(const DesignCandidate& c) {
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
  if (c.ranked && c.mc.sampled) {
    j.update(sampledJson(c.mc));
    j["avg_resets"] = c.mc.avg_resets;
  }
  return j;
}

// Table feas-sol, one row per feasible point (the paper prints one column per point); with
// the sampled Monte Carlo also its noisy columns (transient ||e||2 %, steady RMS ratio, resets).
void printTable(std::ostream& out, const std::vector<DesignCandidate>& cands, size_t chosen, bool markdown,
                bool sampled) {
  const char* sep = markdown ? " | " : "  ";
  if (markdown)
    out << "| # | lambda_f | lambda_j | tau_j | margin t | F indefinite | LMI-stab3 | sector % | "
           "‖e‖₂ > 1 % | T_s > 1 % | both > 1 % | avg ‖e‖₂ % |"
        << (sampled ? " transient ‖e‖₂ % | steady RMS R/C | resets/run |" : "") << "\n|"
        << std::string("---|") + "---|---|---|---|---|---|---|---|---|---|---|" << (sampled ? "---|---|---|" : "")
        << "\n";
  else
    out << "  #  lambda_f  lambda_j  tau_j  margin_t  F_indef  stab3     sector%  l2>1%  Ts>1%  "
           "both>1%  avg_l2%" << (sampled ? "  trans%  rms_R/C  resets" : "") << "\n";
  for (size_t i = 0; i < cands.size(); ++i) {
    const DesignCandidate& c = cands[i];
    std::ostringstream row;
    if (markdown) row << "| ";
    row << (i == chosen ? "*" : " ") << (i + 1) << sep << formatFixed(c.lmi.point.lambda_f, 1) << sep
        << formatFixed(c.lmi.point.lambda_j, 1) << sep << formatFixed(c.lmi.point.tau_j, 1) << sep
        << formatFixed(c.lmi.t, 4) << sep << (c.lmi.f_indefinite ? "yes" : "no ") << sep
        << c.lmi.stab3.verdict() << sep << formatFixed(100.0 * c.lmi.sector_share, 1);
    if (c.ranked)
      row << sep << formatFixed(c.mc.l2_improved_share, 1) << sep << formatFixed(c.mc.ts_improved_share, 1) << sep
          << formatFixed(c.mc.both_improved_share, 1) << sep << formatFixed(c.mc.avg_l2_improvement, 2);
    else
      row << sep << "-" << sep << "-" << sep << "-" << sep << "-";
    if (sampled && c.ranked)
      row << sep << formatFixed(c.mc.avg_transient_l2_improvement, 1) << sep << formatFixed(c.mc.steadyRmsRatio(), 3)
          << sep << formatFixed(c.mc.avg_resets, 1);
    else if (sampled)
      row << sep << "-" << sep << "-" << sep << "-";
    if (markdown) row << " |";
    out << row.str() << "\n";
  }
}

// --sdp=, else the environment's RESET_UIO_SDP, else the configured default; errors name the
// one that was given (command.h maps both to exit code 2).
SdpBackend sdpBackendFromFlags(const CliArgs& cli, SdpBackend fallback) {
  if (cli.has("sdp")) return sdpBackendFromString(cli.get("sdp", ""), "sdp");
  const char* env = std::getenv("RESET_UIO_SDP");
  if (env && *env) return sdpBackendFromString(env, "RESET_UIO_SDP");
  return fallback;
}

DesignOptions options(const CliArgs& cli, const YAML::Node& plant_root, const PlantConfig& plant) {
  DesignOptions o = parseDesignOptions(plant_root, plant.sys.C);
  const int jobs = static_cast<int>(cli.getInt("jobs", 2, 1, 64));
  o.lmi.options.jobs = jobs;
  o.monte_carlo.jobs = jobs;
  o.monte_carlo.trials = static_cast<int>(cli.getInt("trials", o.monte_carlo.trials, 1));
  o.monte_carlo.seed = static_cast<std::uint64_t>(cli.getInt("seed", static_cast<long>(o.monte_carlo.seed), 0));
  o.monte_carlo.supervisor.law = resetLawFromInt(static_cast<int>(
      cli.getInt("law", static_cast<long>(o.monte_carlo.supervisor.law), kFirstResetLaw, kLastResetLaw)));
  o.monte_carlo.sampling = samplingFromFlags(cli, o.monte_carlo.sampling);
  if (cli.has("u")) o.monte_carlo.make_u = signalFromFlag(cli.get("u", ""), "u", plant.sys.q());
  if (cli.has("v")) o.monte_carlo.make_v = signalFromFlag(cli.get("v", ""), "v", plant.sys.m());
  // The default criterion follows the flags too (parseDesignOptions saw the file only).
  o.criterion = cli.has("criterion") ? rankCriterionFromString(cli.get("criterion", ""))
                                     : defaultCriterion(o.monte_carlo.sampling);
  o.reset_penalty = cli.getDouble("reset-penalty", o.reset_penalty);
  o.lmi.options.objective =
      lmiObjectiveFromString(cli.get("objective", toString(o.lmi.options.objective)), "objective");
  o.lmi.options.sdp.backend = sdpBackendFromFlags(cli, o.lmi.options.sdp.backend);
  const StartFlags start = startFromFlags(cli);  // over plant.yaml monte_carlo: x_hat0, slab_k
  if (start.mode) {
    o.monte_carlo.x_hat0_mode = *start.mode;
    o.monte_carlo.x_hat0 = start.x_hat0;
  }
  o.monte_carlo.slab_k = start.slab_k.value_or(o.monte_carlo.slab_k);
  o.monte_carlo.validate(plant.sys.n());
  return o;
}

void printJson(const DesignResult& r, const std::string& out_path) {
  nlohmann::json j;
  j["feasible"] = nlohmann::json::array();
  for (const DesignCandidate& c : r.feasible) j["feasible"].push_back(candidateJson(c));
  j["chosen"] = candidateJson(r.best());
  j["chosen"]["monte_carlo"] = toJson(r.best().mc);
  j["chosen"]["output"] = out_path;
  j["grid_points"] = r.grid_points;
  j["warnings"] = r.warnings;
  std::cout << j.dump(2) << "\n";
}

int run(const std::vector<std::string>& args) {
  std::set<std::string> value_flags = {"output", "report", "trials", "seed", "law", "criterion",
                                       "reset-penalty", "objective", "jobs", "xhat0", "slab-k", "gain",
                                       "sdp"};
  value_flags.insert(std::begin(kSamplingFlags), std::end(kSamplingFlags));
  const CliArgs cli(args, value_flags, {"json", "quiet", "no-pictures"});
  const std::string plant_path = cli.positional(0, "PLANT.yaml");
  if (!cli.has("output")) throw UsageError("missing -o OBSERVER.yaml");
  const std::string out_path = cli.get("output", "");
  // Every output path is checked before the design runs: all files are written or none.
  requireWritable(out_path);
  if (cli.has("report")) requireWritable(cli.get("report", ""));
  const bool quiet = cli.has("quiet");
  const YAML::Node plant_root = loadYamlFile(plant_path);
  const PlantConfig plant = parsePlantConfig(plant_root, UnknownKeys::kReject);  // as loadPlantConfig
  const DesignOptions o = options(cli, plant_root, plant);
  const GainChoice gain = gainChoiceFromString(cli.get("gain", "declared"));  // an error names --gain

  ProgressBar grid_bar("LMI grid (" + std::to_string(o.lmi.grid.size()) + " points)", quiet);
  std::optional<ProgressBar> mc_bar;
  DesignProgress progress;
  progress.grid = [&](size_t done, size_t total) { grid_bar.update(done, total); };
  progress.grid_done = [&](const DesignResult& r) {
    // Numerical concerns, on stderr and in --json "warnings" (see observer_design.h).
    for (const std::string& w : r.warnings) std::cerr << "ruio_design design: warning: " << w << "\n";
    grid_bar.finish(std::to_string(r.feasible.size()) + " feasible, " + std::to_string(r.indefinite) +
                    " with F indefinite");
    if (r.rankable > 0)
      mc_bar.emplace("Monte Carlo ranking (" + std::to_string(r.rankable) + " points x " +
                         std::to_string(o.monte_carlo.trials) + " trials)", quiet);
  };
  progress.ranking = [&](size_t done, size_t total) { mc_bar->update(done, total); };
  GainDesignResult joint = designObserverWithGain(plant, o, gain, progress);
  if (mc_bar) mc_bar->finish();
  DesignResult& r = joint.designs[joint.chosen];
  r.observer.notes["source"] = "ruio_design design " + plant_path;
  r.observer.notes["sdp"] = toString(o.lmi.options.sdp.backend);
  writeObserverConfig(r.observer, out_path);
  if (cli.has("report")) {
    std::ostringstream table;
    printTable(table, r.feasible, r.chosen, true, o.monte_carlo.sampling.sampled());
    for (const std::string& w : writeDesignReport({cli.get("report", ""), plant_path, out_path, table.str(),
                                                   !cli.has("no-pictures")}, r, o))
      std::cerr << "ruio_design design: warning: " << w << "\n";
  }

  if (cli.has("json")) {
    printJson(r, out_path);
  } else {
    printTable(std::cout, r.feasible, r.chosen, false, o.monte_carlo.sampling.sampled());
    const DesignCandidate& best = r.best();
    std::cout << "chosen (*): lambda_f = " << best.lmi.point.lambda_f << ", lambda_j = "
              << best.lmi.point.lambda_j << ", tau_j = " << best.lmi.point.tau_j << "; "
              << r.observer.notes.at("monte_carlo") << "\n";
    if (gain == GainChoice::kJoint)
      for (size_t g = 0; g < joint.candidates.size(); ++g)
        std::cout << "gain " << (g == joint.chosen ? "*" : " ") << r.observer.notes.at("gain_candidate_" + std::to_string(g + 1))
                  << "\n";
    std::cout << "gain: " << r.observer.notes.at("gain") << "\nwritten: " << out_path << "\n";
  }
  return kOk;
}

const RegisterCommand kRegister({"design", "grid of Theorem 1 LMIs + Monte Carlo ranking -> observer.yaml",
                                 kUsage, run,
                                 {{"criterion", "--criterion"}, {"reset_penalty", "--reset-penalty"},
                                  {"sample_rate", "--sample-rate"}, {"noise_sigma", "--noise-sigma"},
                                  {"transient", "--transient"}, {"reset_floor", "--reset-floor"},
                                  {"objective", "--objective"}, {"monte_carlo/x_hat0", "--xhat0"},
                                  {"monte_carlo/slab_k", "--slab-k"}, {"gain", "--gain"}, {"sdp", "--sdp"},
                                  {"RESET_UIO_SDP", "RESET_UIO_SDP"}}});

}  // namespace
}  // namespace reset_uio::tools
