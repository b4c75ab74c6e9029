#include "benchmark_report.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "output_format.h"
#include "python_script.h"
#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/common/number_text.h"

namespace reset_uio::tools {
namespace {

namespace fs = std::filesystem;

constexpr double kKalmanFactor = 2.0;  // the benchmark's goal: R-UIO within 2x of the better Kalman baseline

std::string number(double v) { return std::isfinite(v) ? formatShort(v) : "-"; }

std::vector<const BenchmarkCell*> plantCells(const BenchmarkRun& run, const std::string& plant) {
  std::vector<const BenchmarkCell*> out;
  for (const BenchmarkCell& c : run.cells)
    if (c.plant == plant) out.push_back(&c);
  return out;
}

const EstimatorCellMetrics* find(const BenchmarkCell& c, const std::string& name) {
  for (const EstimatorCellMetrics& e : c.estimators)
    if (e.estimator == name) return &e;
  return nullptr;
}

bool isKalman(const std::string& name) { return name == "augmented KF" || name == "GDM"; }

constexpr double kGdmFactor = 1.05;  // the sampled R-UIO's goals: within 5 % of GDM

// Per plant, the sampled R-UIO's goals against GDM, its own C-UIO and the augmented KF:
// noise-free transient ≤ 1.05× GDM's; σ > 0 steady RMS ≤ 1.05× GDM's and transient ≤ GDM's;
// never worse than its C-UIO (transient and steady, 2 % tolerance on the steady RMS);
// transient within 2× of the augmented KF's. Empty without the sampled columns.
std::string sampledGoals(const BenchmarkRun& run, const BenchmarkPlant& plant) {
  int free_cells = 0, free_ok = 0, noisy = 0, steady_ok = 0, transient_ok = 0, cells = 0, own_ok = 0, kf_ok = 0;
  for (const BenchmarkCell* c : plantCells(run, plant.name)) {
    const EstimatorCellMetrics *r = find(*c, "sampled R-UIO"), *b = find(*c, "sampled C-UIO"), *g = find(*c, "GDM"),
                               *kf = find(*c, "augmented KF");
    if (!r || !b || !g || !kf) continue;
    ++cells;
    own_ok += r->transient_l2 <= b->transient_l2 * (1.0 + 1e-9) && r->steady_rms <= kSteadyRmsTolerance * b->steady_rms;
    kf_ok += r->transient_l2 <= kKalmanFactor * kf->transient_l2;
    if (c->noise_sigma == 0.0) {
      ++free_cells;
      free_ok += r->transient_l2 <= kGdmFactor * g->transient_l2;
      continue;
    }
    ++noisy;
    steady_ok += r->steady_rms <= kGdmFactor * g->steady_rms;
    transient_ok += r->transient_l2 <= g->transient_l2;
  }
  if (cells == 0) return "";
  std::ostringstream out;
  out << "Sampled R-UIO: noise-free transient ≤ 1.05× GDM's in " << free_ok << "/" << free_cells
      << "; σ > 0: steady RMS ≤ 1.05× GDM's in " << steady_ok << "/" << noisy << ", transient ≤ GDM's in "
      << transient_ok << "/" << noisy << "; never worse than its C-UIO in " << own_ok << "/" << cells
      << "; transient within 2× of the augmented KF's in " << kf_ok << "/" << cells << ".";
  return out.str();
}

// Per plant: in how many cells the R-UIO's transient ‖e‖₂ beats the C-UIO's, its steady RMS
// stays within 2 % of the C-UIO's, and (with Kalman columns) its transient ‖e‖₂ is within 2×
// of the better Kalman filter's.
std::string winCounts(const BenchmarkRun& run, const BenchmarkPlant& plant) {
  int cells = 0, beats = 0, quiet = 0, near_kalman = 0, with_kalman = 0;
  for (const BenchmarkCell* c : plantCells(run, plant.name)) {
    const EstimatorCellMetrics *r = find(*c, "R-UIO"), *b = find(*c, "C-UIO");
    if (!r || !b) continue;
    ++cells;
    beats += r->transient_l2 < b->transient_l2;
    quiet += r->steady_rms <= kSteadyRmsTolerance * b->steady_rms;
    double best = INFINITY;
    for (const EstimatorCellMetrics& e : c->estimators)
      if (isKalman(e.estimator)) best = std::min(best, e.transient_l2);
    if (std::isfinite(best)) {
      ++with_kalman;
      near_kalman += r->transient_l2 <= kKalmanFactor * best;
    }
  }
  std::ostringstream out;
  out << plant.name << ": R-UIO transient ‖e‖₂ below the C-UIO's in " << beats << "/" << cells
      << " cells, steady RMS within 2 % of the C-UIO's in " << quiet << "/" << cells;
  if (with_kalman) out << ", transient ‖e‖₂ within 2× of the better Kalman filter's in " << near_kalman << "/" << with_kalman;
  out << ".";
  const std::string sampled = sampledGoals(run, plant);
  if (!sampled.empty()) out << " " << sampled;
  return out.str();
}

void writeCellsCsv(const BenchmarkRun& run, const std::string& path) {
  std::ostringstream out;
  out << std::setprecision(12)
      << "plant,signal,noise_sigma,estimator,transient_l2,transient_l2_max,steady_rms,v_hat_rms,resets,cpu_us\n";
  for (const BenchmarkCell& c : run.cells)
    for (const EstimatorCellMetrics& e : c.estimators)
      out << c.plant << ',' << c.signal << ',' << c.noise_sigma << ',' << e.estimator << ',' << e.transient_l2 << ','
          << e.transient_l2_max << ',' << e.steady_rms << ',' << e.v_hat_rms << ',' << e.resets << ','
          << e.cpu_us_per_sample << '\n';
  writeFileAtomically(path, out.str());
}

std::string fullTable(const BenchmarkRun& run, const BenchmarkPlant& plant) {
  std::ostringstream md;
  md << "| v | σ | estimator | transient ‖e‖₂ (mean) | (worst trial) | steady RMS ‖e‖ | v̂ RMS error | resets/run | "
        "CPU µs/sample |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const BenchmarkCell* c : plantCells(run, plant.name))
    for (const EstimatorCellMetrics& e : c->estimators)
      md << "| " << c->signal << " | " << formatShort(c->noise_sigma) << " | " << e.estimator << " | "
         << number(e.transient_l2) << " | " << number(e.transient_l2_max) << " | " << number(e.steady_rms) << " | "
         << number(e.v_hat_rms) << " | "
         << (e.estimator == "R-UIO" || e.estimator == "sampled R-UIO" ? formatShort(e.resets) : "-") << " | "
         << formatFixed(e.cpu_us_per_sample, 2) << " |\n";
  return md.str();
}

// The comment block a plant file opens with (its model and sources), without the '#'s.
std::string leadingComments(const std::string& path) {
  std::ifstream in(path);
  std::string line, text;
  while (std::getline(in, line) && line.rfind('#', 0) == 0)
    text += line.substr(line.rfind("# ", 0) == 0 ? 2 : 1) + "\n";
  return text;
}

// The pictures go to img/ beside the report (doc/img/benchmark_<plant>.png), where the project keeps images.
std::string pictureStem(const std::string& stem) {
  const fs::path s(stem);
  return (s.parent_path() / "img" / s.filename()).string();
}

std::string pictureName(const std::string& stem, const std::string& plant) {
  return pictureStem(stem) + "_" + plant + ".png";
}

}  // namespace

std::string benchmarkSummary(const BenchmarkRun& run) {
  std::ostringstream md;
  md << "| plant | σ | transient ‖e‖₂: ";
  for (size_t i = 0; i < run.estimators.size(); ++i) md << (i ? " / " : "") << run.estimators[i];
  md << " | steady RMS: ";
  for (size_t i = 0; i < run.estimators.size(); ++i) md << (i ? " / " : "") << run.estimators[i];
  md << " |\n|---|---|---|---|\n";
  for (const BenchmarkPlant& plant : run.suite.plants) {
    for (double sigma : run.suite.options.noise_sigmas) {
      std::map<std::string, std::pair<double, double>> sums;  // estimator → (transient, steady)
      int count = 0;
      for (const BenchmarkCell* c : plantCells(run, plant.name)) {
        if (c->noise_sigma != sigma) continue;
        ++count;
        for (const EstimatorCellMetrics& e : c->estimators) {
          sums[e.estimator].first += e.transient_l2;
          sums[e.estimator].second += e.steady_rms;
        }
      }
      if (!count) continue;
      md << "| " << plant.name << " | " << formatShort(sigma) << " | ";
      for (size_t i = 0; i < run.estimators.size(); ++i)
        md << (i ? " / " : "") << formatShort(sums[run.estimators[i]].first / count);
      md << " | ";
      for (size_t i = 0; i < run.estimators.size(); ++i)
        md << (i ? " / " : "") << formatShort(sums[run.estimators[i]].second / count);
      md << " |\n";
    }
  }
  md << "\nMeans over the " << (run.suite.plants.empty() ? 0 : run.suite.plants.front().signals.size())
     << " unknown inputs of each plant, " << run.suite.options.trials << " trial(s) per cell.\n";
  for (const BenchmarkPlant& plant : run.suite.plants) md << "\n" << winCounts(run, plant);
  md << "\n";
  return md.str();
}

nlohmann::json benchmarkJson(const BenchmarkRun& run) {
  nlohmann::json j;
  j["trials"] = run.suite.options.trials;
  j["seed"] = run.suite.options.seed;
  j["noise_sigmas"] = run.suite.options.noise_sigmas;
  j["estimators"] = run.estimators;
  j["wall_seconds"] = run.wall_seconds;
  j["cells"] = nlohmann::json::array();
  for (const BenchmarkCell& c : run.cells) {
    nlohmann::json cell = {{"plant", c.plant}, {"signal", c.signal}, {"noise_sigma", c.noise_sigma}};
    for (const EstimatorCellMetrics& e : c.estimators)
      cell["estimators"][e.estimator] = {{"transient_l2", numberOrNull(e.transient_l2)},
                                         {"transient_l2_max", numberOrNull(e.transient_l2_max)},
                                         {"steady_rms", numberOrNull(e.steady_rms)},
                                         {"v_hat_rms", numberOrNull(e.v_hat_rms)},
                                         {"resets", e.resets},
                                         {"cpu_us_per_sample", e.cpu_us_per_sample}};
    j["cells"].push_back(cell);
  }
  return j;
}

std::vector<std::string> writeBenchmarkReport(const BenchmarkRun& run, const std::string& path, bool pictures) {
  const fs::path md_path(path);
  const std::string stem = md_path.extension() == ".md" ? (md_path.parent_path() / md_path.stem()).string() : path;
  const std::string base = fs::path(stem).filename().string();
  const std::string data_dir = stem + "_data";
  std::error_code ec;
  fs::create_directory(data_dir, ec);  // not create_directories: a missing report folder stays an I/O error
  if (ec) throw Error(ErrorKind::kIo, data_dir, "cannot create the folder (" + ec.message() + ")");
  const std::string csv = data_dir + "/cells.csv";
  writeCellsCsv(run, csv);

  std::vector<std::string> warnings;
  std::string missing;  // why the pictures are missing, for the Markdown
  if (pictures) {
    for (const BenchmarkPlant& p : run.suite.plants) fs::remove(pictureName(stem, p.name), ec);  // no stale picture
    fs::create_directory(fs::path(pictureStem(stem)).parent_path(), ec);  // img/ beside the report
    std::string looked;
    const std::string script = findScript("plot_benchmark.py", "RUIO_PLOT_BENCHMARK", &looked);
    missing = script.empty() ? "plot_benchmark.py not found (looked in " + looked + "; set RUIO_PLOT_BENCHMARK)"
                             : runPythonScript(script, {csv, pictureStem(stem)}, data_dir + "/plot.log");
    for (const BenchmarkPlant& p : run.suite.plants)
      if (missing.empty() && !fs::exists(pictureName(stem, p.name)))
        missing = script + " did not write " + pictureName(stem, p.name);
    if (!missing.empty()) warnings.push_back("benchmark pictures missing: " + missing);
    else fs::remove(data_dir + "/plot.log", ec);  // kept only to explain a failure
  } else {
    missing = "--no-pictures";
  }

  const BenchmarkOptions& o = run.suite.options;
  std::ostringstream md;
  md << "# Estimator benchmark\n\n"
     << "Generated by `" << run.command << "` (" << o.trials << " trial(s) per cell, seed " << o.seed << ", "
     << formatFixed(run.wall_seconds, 0) << " s wall on the machine that ran it); do not edit, run it again. "
     << "The data is in `" << base << "_data/cells.csv`, the pictures are drawn from it by "
     << "`python3 scripts/plot_benchmark.py " << base << "_data/cells.csv img/" << base << "`.\n\n"
     << "Every cell is the mean over its trials of the node's sampled path (`simulateSampled`'s loop): the plant "
        "sampled exactly at its rate, u = 0, v held over each step, white noise of std σ on every output; "
        "trial k starts from the k-th x(0) drawn from the plant's `monte_carlo:` box, noise seed "
     << o.seed << " + k; the same k gives the same x(0) and noise in every cell of a plant. "
        "Start `x_hat0: from_output` (each plant says which it has), as users run the node: every estimator "
        "from x̂(0) = c + C⁺(y(0) − C c) (c the box centre, C⁺ the pseudo-inverse: y(0) in the measured "
        "directions, c in the others) on the whole x(0) box; the R-UIO's vertex set = that box cut by the slab "
        "|C x − y(0)| ≤ `slab_k` σ; the Kalman filters from the same x̂(0) with P0 = the mean square error of "
        "x̂(0) over the box, whose own first update with y(0) (R = σ² I) shrinks P along the measured "
        "directions to ≤ σ², the slab's Gaussian form (the node's `KalmanBaselines` start). All four get the "
        "same box, the same y(0) and the same σ; none knows more than another. Start `zero` (the paper's protocol): x̂(0) = 0 "
        "for all, the R-UIO's box the Monte Carlo trial's (measured states pinned, the others ± `half_width`). "
        "transient ‖e‖₂ = ‖e‖₂ over [0, transient]; steady RMS = RMS of ‖e‖ after it; v̂ RMS error = RMS of "
        "‖v̂ − v‖ after it (v the value held over the last interval; `-`: the estimator gives no v̂, the "
        "UIOs' v̂ is another issue); resets/run: the R-UIO's; CPU µs/sample: std::chrono::steady_clock around "
        "each estimator's step, indicative only (it depends on the machine and its load; the R-UIO's step also "
        "flows its C-UIO, as the node runs it).\n\n"
     << "## Summary\n\n" << benchmarkSummary(run) << "\n";
  for (const BenchmarkPlant& p : run.suite.plants) {
    md << "## " << p.name << "\n\n"
       << p.observer.plant.n() << " states, " << p.observer.plant.p() << " outputs, " << p.observer.plant.m()
       << " unknown input(s); " << formatShort(p.sample_rate) << " Hz, " << formatShort(p.t_end)
       << " s per run, transient window " << formatShort(p.transient) << " s, start `x_hat0: "
       << benchmarkStartName(p.x_hat0_mode) << "`; R-UIO at λ_f = "
       << formatShort(p.observer.reset.lambda_f) << ", λ_j = " << formatShort(p.observer.reset.lambda_j)
       << ", τ_j = " << formatShort(p.observer.reset.tau_j) << " (`" << p.observer_file << "`). Unknown inputs:";
    for (const BenchmarkSignal& s : p.signals) {
      YAML::Emitter e;
      e << YAML::Flow << s.spec;
      md << " `" << s.name << "` = `" << e.c_str() << "`;";
    }
    md << "\n\n";
    if (const std::string about = leadingComments(p.plant_file); !about.empty())
      md << "The model, from `" << p.plant_file << "`:\n\n```text\n" << about << "```\n\n";
    if (missing.empty())
      md << "![" << p.name << ": transient ‖e‖₂ and steady RMS per unknown input against σ](img/" << base << "_"
         << p.name << ".png)\n\n";
    else
      md << "*No picture: " << missing << ".*\n\n";
    md << fullTable(run, p) << "\n";
  }
  writeFileAtomically(path, md.str());
  return warnings;
}

}  // namespace reset_uio::tools
