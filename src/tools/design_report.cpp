#include "design_report.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "fault_table.h"
#include "output_format.h"
#include "python_script.h"
#include "trajectory_csv.h"
#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/common/number_text.h"
#include "reset_uio/core/simulation/sampled_simulation.h"

namespace reset_uio::tools {
namespace {

namespace fs = std::filesystem;

// The noisy run's rate when the plant declares no sample_rate (the node's usual 100 Hz,
// config/paper_example_sim.yaml); its sigma is then 0.
constexpr double kDefaultRunRate = 100.0;
const char* const kPictureKinds[] = {"map", "mc", "run"};

struct ReportPaths {
  std::string md, stem, data_dir, base;  // base: the stem's file name, for links relative to md
  std::string png(const std::string& kind) const { return stem + "_" + kind + ".png"; }
  std::string data(const std::string& name) const { return data_dir + "/" + name; }
  std::string link(const std::string& name) const {  // relative to FILE.md, spaces escaped
    std::string out;
    for (char c : name) out += c == ' ' ? std::string("%20") : std::string(1, c);
    return out;
  }
};

ReportPaths reportPaths(const std::string& md) {
  const fs::path p(md);
  ReportPaths r;
  r.md = md;
  r.stem = p.extension() == ".md" ? (p.parent_path() / p.stem()).string() : md;
  r.base = fs::path(r.stem).filename().string();
  r.data_dir = r.stem + "_data";
  return r;
}

std::ofstream openData(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw Error(ErrorKind::kIo, path, "cannot write the file (--report data)");
  out << std::setprecision(12);
  return out;
}

void closeData(std::ofstream& out, const std::string& path) {
  if (!out.flush()) throw Error(ErrorKind::kIo, path, "write failed (--report data)");
}

// Position of each feasible point in the ranking (1 = best; 0 = not ranked). Stable in
// grid order, as designObserver's choice (a later point replaces only when strictly better).
std::vector<size_t> rankPositions(const DesignResult& r, RankCriterion criterion) {
  std::vector<size_t> order;
  for (size_t i = 0; i < r.feasible.size(); ++i)
    if (r.feasible[i].ranked) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return ranksBetter(r.feasible[a].mc, r.feasible[b].mc, criterion);
  });
  std::vector<size_t> rank(r.feasible.size(), 0);
  for (size_t k = 0; k < order.size(); ++k) rank[order[k]] = k + 1;
  return rank;
}

void writeGridCsv(const std::string& path, const DesignResult& r, const std::vector<size_t>& rank) {
  std::ofstream out = openData(path);
  out << "lambda_f,lambda_j,tau_j,margin_t,feasible,f_indefinite,implied,rank,chosen,"
         "l2_improved_share,ts_improved_share,both_improved_share,avg_l2_improvement\n";
  size_t next = 0;  // r.feasible is the feasible points in grid order
  for (const DesignGridPoint& g : r.grid) {
    out << g.point.lambda_f << ',' << g.point.lambda_j << ',' << g.point.tau_j << ',' << g.t << ','
        << g.feasible << ',' << g.f_indefinite << ',' << g.implied;
    const size_t i = g.feasible ? next++ : r.feasible.size();
    if (i < r.feasible.size() && r.feasible[i].ranked) {
      const MonteCarloSummary& mc = r.feasible[i].mc;
      out << ',' << rank[i] << ',' << (i == r.chosen) << ',' << mc.l2_improved_share << ','
          << mc.ts_improved_share << ',' << mc.both_improved_share << ',' << mc.avg_l2_improvement;
    } else {
      out << ",,0,,,,";
    }
    out << '\n';
  }
  closeData(out, path);
}

// The chosen point's trials; the steady RMS and transient ||e||2 exist on the sampled path only.
void writeRunsCsv(const std::string& path, const DesignResult& r, const DesignOptions& o) {
  const int n = static_cast<int>(r.observer.plant.n());
  const Matrix X0 = monteCarloInitialStates(n, o.monte_carlo);
  const bool sampled = o.monte_carlo.sampling.sampled();
  std::ofstream out = openData(path);
  const auto sampledOnly = [&](double v) {
    out << ',';
    if (sampled) out << v; else out << "nan";
  };
  out << "trial";
  for (int i = 1; i <= n; ++i) out << ",x0_" << i;
  out << ",l2_baseline,l2_reset,ts_baseline,ts_reset,steady_rms_baseline,steady_rms_reset,"
         "transient_l2_baseline,transient_l2_reset,l2_improvement,ts_improvement,resets\n";
  for (size_t k = 0; k < r.chosen_runs.size(); ++k) {
    const RunComparison& c = r.chosen_runs[k];
    out << k + 1;
    for (int i = 0; i < n; ++i) out << ',' << (static_cast<long>(k) < X0.cols() ? X0(i, k) : 0.0);
    out << ',' << c.baseline.l2_norm << ',' << c.reset.l2_norm << ',' << c.baseline.settling_time << ','
        << c.reset.settling_time;
    for (double v : {c.baseline.steady_rms, c.reset.steady_rms, c.baseline.transient_l2, c.reset.transient_l2})
      sampledOnly(v);
    out << ',' << c.l2_improvement << ',' << c.ts_improvement << ',' << c.resets << '\n';
  }
  closeData(out, path);
}

// One sampled run of the chosen design from the upper corner of the Monte Carlo box, set up
// as a Monte Carlo trial (monteCarloTrialOptions), with the plant's rate and sigma.
struct NoisyRun {
  SamplingOptions sampling;
  bool defaulted = false;  // the plant declares no sample_rate: kDefaultRunRate, sigma 0
  Vector x0;
  SimulationResult result;
};

NoisyRun noisyRun(const DesignResult& r, const DesignOptions& o) {
  NoisyRun run;
  run.sampling = o.monte_carlo.sampling;
  run.defaulted = !run.sampling.sampled();
  if (run.defaulted) {
    run.sampling.sample_rate = kDefaultRunRate;
    run.sampling.noise_sigma = 0.0;
  }
  run.x0 = monteCarloBox(static_cast<int>(r.observer.plant.n()), o.monte_carlo).upper;
  SimulationOptions sim = monteCarloTrialOptions(r.observer, o.monte_carlo, run.x0);
  sim.record = true;
  run.result = simulateSampled(r.observer, sim, run.sampling);
  return run;
}

nlohmann::json metricsJson(const RunMetrics& m) {
  return {{"l2_norm", m.l2_norm}, {"settling_time", m.settling_time},
          {"transient_l2", m.transient_l2}, {"steady_rms", numberOrNull(m.steady_rms)}};
}

void writeSummaryJson(const std::string& path, const DesignReportRequest& q, const DesignResult& r,
                      const DesignOptions& o, const NoisyRun* run, const std::vector<size_t>& rank) {
  const DesignCandidate& best = r.best();
  nlohmann::json j;
  j["plant"] = q.plant_path;
  j["observer"] = q.observer_path;
  j["criterion"] = toString(o.criterion);
  j["law"] = static_cast<int>(o.monte_carlo.supervisor.law);
  j["trials"] = o.monte_carlo.trials;
  j["seed"] = o.monte_carlo.seed;
  j["grid"] = {{"points", r.grid_points}, {"feasible", r.feasible.size()}, {"indefinite", r.indefinite},
               {"lambda_f", o.lmi.grid.lambda_f}, {"lambda_j", o.lmi.grid.lambda_j},
               {"tau_j", o.lmi.grid.tau_j}, {"margin", o.lmi.options.margin}};
  j["chosen"] = {{"lambda_f", best.lmi.point.lambda_f}, {"lambda_j", best.lmi.point.lambda_j},
                 {"tau_j", best.lmi.point.tau_j}, {"margin", best.lmi.t}, {"rank", rank[r.chosen]},
                 {"monte_carlo", {{"l2_improved_share", best.mc.l2_improved_share},
                                  {"ts_improved_share", best.mc.ts_improved_share},
                                  {"both_improved_share", best.mc.both_improved_share},
                                  {"avg_l2_improvement", best.mc.avg_l2_improvement},
                                  {"avg_ts_improvement", best.mc.avg_ts_improvement}}}};
  const SamplingOptions& s = o.monte_carlo.sampling;
  j["monte_carlo"] = {{"sampled", s.sampled()}, {"sample_rate", s.sample_rate}, {"noise_sigma", s.noise_sigma},
                      {"t_end", o.monte_carlo.t_end}, {"transient", s.transient}};
  if (run) {
    nlohmann::json times = nlohmann::json::array();  // run.csv has one row per sample: no double rows
    for (const ResetRecord& rec : run->result.resets) times.push_back(rec.t);
    const InitialBox box = monteCarloBox(static_cast<int>(run->x0.size()), o.monte_carlo);
    j["run"] = {{"sample_rate", run->sampling.sample_rate}, {"noise_sigma", run->sampling.noise_sigma},
                {"noise_seed", run->sampling.noise_seed}, {"defaulted", run->defaulted},
                {"transient", run->sampling.transient}, {"x0", toJson(run->x0)},
                {"monte_carlo_box", {{"lower", toJson(box.lower)}, {"upper", toJson(box.upper)}}},
                {"v_floor", run->result.v_floor}, {"resets", run->result.resets.size()}, {"reset_times", times},
                {"baseline", metricsJson(run->result.baseline)}, {"reset", metricsJson(run->result.reset)}};
  }
  std::ofstream out = openData(path);
  out << j.dump(2) << "\n";
  closeData(out, path);
}

// What the Markdown says about the pictures.
struct PictureState {
  std::vector<std::string> drawn;  // kinds whose PNG exists
  std::string note;                // why some are missing ("" = none)
};

std::string markdown(const DesignReportRequest& q, const ReportPaths& p, const DesignResult& r,
                     const DesignOptions& o, const NoisyRun* run, const PictureState& pics) {
  const DesignCandidate& best = r.best();
  const auto has = [&](const std::string& kind) {
    return std::find(pics.drawn.begin(), pics.drawn.end(), kind) != pics.drawn.end();
  };
  const auto picture = [&](std::ostringstream& md, const std::string& kind, const std::string& alt,
                           const std::string& caption) {
    if (has(kind)) md << "![" << alt << "](" << p.link(p.base + "_" + kind + ".png") << ")\n\n";
    md << "*" << caption << "*\n\n";
  };
  std::ostringstream md;
  md << "# R-UIO design report\n\nPlant: `" << q.plant_path << "`, observer: `" << q.observer_path << "`.\n\n"
     << "Grid: " << r.grid_points << " points, " << r.feasible.size() << " feasible (Theorem 1, margin > "
     << o.lmi.options.margin << "), " << r.indefinite << " with F indefinite, ranked by Monte Carlo ("
     << o.monte_carlo.trials << " trials, seed " << o.monte_carlo.seed << ", law "
     << static_cast<int>(o.monte_carlo.supervisor.law) << ", criterion " << toString(o.criterion) << ").\n\n";
  if (!pics.note.empty()) md << "> **No pictures:** " << pics.note << "\n\n";

  md << "## The grid as a map\n\n";
  picture(md, "map", "Theorem 1 and the Monte Carlo rank over the grid",
          "One panel per tau_j, lambda_f across and lambda_j up: grey infeasible, light blue feasible "
          "with F definite (no jump sector, not ranked), coloured by Monte Carlo rank (1 = best, criterion " +
              toString(o.criterion) + ") where F is indefinite; the star is the chosen point.");
  md << "## Feasible points\n\n" << q.table;

  md << "\n## Chosen: lambda_f = " << best.lmi.point.lambda_f << ", lambda_j = " << best.lmi.point.lambda_j
     << ", tau_j = " << best.lmi.point.tau_j << "\n\n";
  for (const auto& [k, v] : r.observer.notes) md << "- " << k << ": " << v << "\n";

  const bool sampled = o.monte_carlo.sampling.sampled();
  md << "\n### Monte Carlo of the chosen point\n\n";
  picture(md, "mc", "Monte Carlo of the chosen point, R-UIO against C-UIO",
          "The chosen point's " + std::to_string(r.chosen_runs.size()) +
              " Monte Carlo trials (the ranking's own runs), R-UIO against C-UIO: ||e||2, 2 % settling "
              "time T_s, steady-state RMS of ||e|| " +
              (sampled ? "after t = " + formatShort(o.monte_carlo.sampling.transient) + " s"
                       : "(none: the Monte Carlo ran the exact path; set sample_rate in the plant)") +
              ", resets per run.");

  md << "### One noisy run of the chosen design\n\n";
  if (run) {
    const SimulationResult& s = run->result;
    picture(md, "run", "One sampled noisy run of the chosen design",
            "x(0) = " + vectorText(run->x0) + ", the upper corner of the Monte Carlo box, x_hat(0) = 0, u = v = 0; "
            "sampled at " + formatShort(run->sampling.sample_rate) + " Hz, noise sigma " +
                formatShort(run->sampling.noise_sigma) +
                (run->defaulted ? " (the plant declares no sample_rate / noise_sigma: 100 Hz and sigma 0 are "
                                  "this report's defaults)" : " (the plant's sample_rate and noise_sigma)") +
                ". Estimates against the truth with the reset instants, and max_i V_i against V_floor = " +
                formatShort(s.v_floor) + (s.v_floor > 0.0 ? "" : " (no floor without noise)") + ".");
    md << "| | C-UIO | R-UIO |\n|---|---|---|\n"
       << "| ‖e‖₂ over [0, " << formatShort(o.monte_carlo.t_end) << "] s | " << formatShort(s.baseline.l2_norm)
       << " | " << formatShort(s.reset.l2_norm) << " |\n"
       << "| T_s (s) | " << formatShort(s.baseline.settling_time) << " | " << formatShort(s.reset.settling_time)
       << " |\n| steady RMS ‖e‖, t > " << formatShort(run->sampling.transient) << " s | "
       << formatShort(s.baseline.steady_rms) << " | " << formatShort(s.reset.steady_rms) << " |\n"
       << "| resets | - | " << s.resets.size() << " |\n\n";
  } else {
    md << "*No run: see the warning above.*\n\n";
  }

  md << "### What the residual can see\n\n";
  try {  // a designed observer has N Hurwitz; the report must not fail on the table anyway
    md << faultTableMarkdown(r.observer) << "\n";
  } catch (const Error& e) {
    md << "*Not computed: " << e.what() << "*\n\n";
  }

  md << "### Matrices\n\n```\n";
  printMatrix(md, "P", best.lmi.P);
  printMatrix(md, "F", best.lmi.F);
  printMatrix(md, "A_R", best.lmi.A_R);
  printMatrix(md, "H", r.observer.H);
  md << "```\n\n## Data\n\n`" << p.base << "_data/`: grid.csv (every grid point), mc_runs.csv (the chosen "
     << "point's trials), run.csv (the noisy run, the columns of `simulate --csv`), summary.json. "
     << "Draw the pictures again with `python3 scripts/plot_design.py " << p.base << "_data`.\n";
  return md.str();
}

// Runs the plotting script on the data; "" when every picture was drawn, else the cause.
std::string drawPictures(const ReportPaths& p) {
  std::string looked;
  const std::string script = findPlotScript(&looked);
  if (script.empty()) return "plot_design.py not found (looked in " + looked + "; set RUIO_PLOT_DESIGN)";
  const std::string log = p.data("plot.log");
  for (const char* kind : kPictureKinds) {  // a stale picture must not pass for a new one
    std::error_code ignored;
    fs::remove(p.png(kind), ignored);
  }
  if (std::string why = runPythonScript(script, {p.data_dir, "--prefix", p.stem}, log); !why.empty()) return why;
  for (const char* kind : kPictureKinds)
    if (!fs::exists(p.png(kind))) return script + " did not write " + p.png(kind) + " (log: " + log + ")";
  return "";
}

}  // namespace

std::string findPlotScript(std::string* looked) { return findScript("plot_design.py", "RUIO_PLOT_DESIGN", looked); }

std::vector<std::string> writeDesignReport(const DesignReportRequest& q, const DesignResult& r,
                                           const DesignOptions& o) {
  const ReportPaths p = reportPaths(q.path);
  std::vector<std::string> warnings;
  const std::vector<size_t> rank = rankPositions(r, o.criterion);

  // The data: a failure is a warning (the Markdown and the observer file matter more).
  std::optional<NoisyRun> run;
  bool data_ok = true;
  const auto attempt = [&](const std::string& what, const std::function<void()>& f) {
    try {
      f();
    } catch (const std::exception& e) {
      data_ok = false;
      warnings.push_back("report: " + what + " not written: " + e.what());
    }
  };
  attempt(p.data_dir, [&] {  // not create_directories: a missing report folder stays an I/O error
    std::error_code ec;
    if (!fs::create_directory(p.data_dir, ec) && !fs::is_directory(p.data_dir))
      throw Error(ErrorKind::kIo, p.data_dir, "cannot create the folder: " + ec.message());
  });
  if (data_ok) {
    attempt("grid.csv", [&] { writeGridCsv(p.data("grid.csv"), r, rank); });
    attempt("mc_runs.csv", [&] { writeRunsCsv(p.data("mc_runs.csv"), r, o); });
    attempt("run.csv (the noisy run)", [&] {
      run = noisyRun(r, o);
      writeTrajectoryCsv(p.data("run.csv"), run->result, "--report");
    });
    attempt("summary.json", [&] { writeSummaryJson(p.data("summary.json"), q, r, o, run ? &*run : nullptr, rank); });
  }

  PictureState pics;
  if (!q.pictures) {
    pics.note = "skipped (--no-pictures)";
  } else if (!data_ok) {
    pics.note = "the report data could not be written (see the warnings)";
  } else {
    // The Markdown first, as if the pictures will come: a report exists whatever happens next.
    pics.drawn.assign(std::begin(kPictureKinds), std::end(kPictureKinds));
    writeFileAtomically(q.path, markdown(q, p, r, o, run ? &*run : nullptr, pics));
    pics.note = drawPictures(p);
    pics.drawn.clear();
    for (const char* kind : kPictureKinds)
      if (fs::exists(p.png(kind))) pics.drawn.push_back(kind);
  }
  if (!pics.note.empty() && q.pictures) warnings.push_back("report pictures missing: " + pics.note);
  writeFileAtomically(q.path, markdown(q, p, r, o, run ? &*run : nullptr, pics));
  return warnings;
}

}  // namespace reset_uio::tools
