// ruio_design benchmark BENCHMARK.yaml: the estimators side by side on the same sampled,
// noisy runs of several plants (estimator_benchmark.h), a table and a picture per plant.
#include <chrono>
#include <iostream>
#include <set>
#include <sstream>

#include "benchmark_report.h"
#include "cli_args.h"
#include "command.h"
#include "progress_bar.h"
#include "reset_uio/core/evaluation/estimator_benchmark.h"
#include "reset_uio/core/io/benchmark_suite_io.h"

namespace reset_uio::tools {
namespace {

const char* kUsage =
    "usage: ruio_design benchmark BENCHMARK.yaml [--report=FILE.md [--no-pictures]] [--trials=N]\n"
    "                             [--plants=NAME,...] [--quick] [--json] [--quiet]\n\n"
    "Runs every estimator (C-UIO, R-UIO of the plant's observer file with the auto reset floor)\n"
    "on the same sampled, noisy runs: per plant of BENCHMARK.yaml (config/benchmark.yaml), per\n"
    "unknown input v of its signals: and per noise sigma of noise_sigmas:, N trials from x(0)\n"
    "drawn from the plant's monte_carlo: box (x_hat0: from_output or zero, see the file), noise\n"
    "seed = seed + trial. Per cell, means over the trials of the transient ||e||2 (over [0,\n"
    "transient]), the steady RMS of ||e|| after it, the RMS error of v_hat (estimators that give\n"
    "one), the resets per run and the CPU time per sample of each estimator's step (indicative).\n"
    "Stdout: the summary (per plant and sigma, means over the signals; the cells the R-UIO wins),\n"
    "--json: every cell. --report=FILE.md: the full tables, FILE_data/cells.csv and a picture\n"
    "per plant, FILE_<plant>.png, by scripts/plot_benchmark.py (python3 + matplotlib; RUIO_PYTHON\n"
    "the interpreter, RUIO_PLOT_BENCHMARK the script; a picture that fails is a warning, exit 0).\n"
    "--trials=N overrides the file's trials; --plants=a,b runs those plants only; --quick runs a\n"
    "small subset (1 trial, the first two signals, the first and last sigma, runs cut to the\n"
    "transient + 2 s) for a smoke test. Progress on stderr (--quiet: none).\n"
    "Exit codes: 0 ok, 2 bad arguments, 3 bad benchmark, plant or observer file, 4 I/O error.\n";

std::vector<std::string> splitNames(const std::string& text) {
  std::vector<std::string> names;
  std::stringstream in(text);
  for (std::string name; std::getline(in, name, ',');)
    if (!name.empty()) names.push_back(name);
  return names;
}

// --plants: the named plants, in the file's order; an unknown name is a UsageError.
void selectPlants(BenchmarkSuite& suite, const std::string& text) {
  const std::vector<std::string> wanted = splitNames(text);
  if (wanted.empty()) throw UsageError("--plants: expected NAME[,NAME...]");
  std::vector<BenchmarkPlant> kept;
  for (const std::string& name : wanted) {
    bool known = false;
    for (const BenchmarkPlant& p : suite.plants) known = known || p.name == name;
    if (!known) {
      std::string names;
      for (const BenchmarkPlant& p : suite.plants) names += (names.empty() ? "" : ", ") + p.name;
      throw UsageError("--plants: no plant '" + name + "' in the benchmark file (it has " + names + ")");
    }
  }
  for (BenchmarkPlant& p : suite.plants)
    for (const std::string& name : wanted)
      if (p.name == name) {
        kept.push_back(std::move(p));
        break;
      }
  suite.plants = std::move(kept);
}

void makeQuick(BenchmarkSuite& suite) {
  constexpr double kQuickSteady = 2.0;  // seconds of steady state: enough samples for an RMS
  suite.options.trials = 1;
  std::vector<double>& sigmas = suite.options.noise_sigmas;
  if (sigmas.size() > 2) sigmas = {sigmas.front(), sigmas.back()};
  for (BenchmarkPlant& p : suite.plants) {
    if (p.signals.size() > 2) p.signals.resize(2);
    p.t_end = std::min(p.t_end, p.transient + kQuickSteady);
  }
}

int run(const std::vector<std::string>& args) {
  const CliArgs cli(args, {"report", "trials", "plants"}, {"json", "quiet", "quick", "no-pictures"});
  const std::string path = cli.positional(0, "BENCHMARK.yaml");
  if (cli.has("no-pictures") && !cli.has("report")) throw UsageError("--no-pictures needs --report=FILE.md");
  BenchmarkRun run;
  run.suite = loadBenchmarkSuite(path);
  if (cli.has("plants")) selectPlants(run.suite, cli.get("plants", ""));
  if (cli.has("quick")) makeQuick(run.suite);
  if (cli.has("trials")) run.suite.options.trials = static_cast<int>(cli.getInt("trials", 1, 1, 1000000));
  run.command = "ruio_design benchmark";
  for (const std::string& a : args) run.command += " " + a;
  const std::vector<BenchmarkEstimatorKind> kinds = benchmarkEstimatorsFor(run.suite.plants);
  for (const BenchmarkEstimatorKind& k : kinds) run.estimators.push_back(k.name);

  int total = 0;
  for (const BenchmarkPlant& p : run.suite.plants)
    total += static_cast<int>(p.signals.size() * run.suite.options.noise_sigmas.size());
  ProgressBar bar("benchmark (" + std::to_string(total) + " cells x " + std::to_string(run.suite.options.trials) +
                      " trials)", cli.has("quiet"));
  const auto start = std::chrono::steady_clock::now();
  run.cells = runBenchmark(run.suite.plants, run.suite.options, kinds,
                           [&](int done, int all) { bar.update(static_cast<size_t>(done), static_cast<size_t>(all)); });
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bar.finish();

  if (cli.has("report"))
    for (const std::string& w : writeBenchmarkReport(run, cli.get("report", ""), !cli.has("no-pictures")))
      std::cerr << "ruio_design benchmark: warning: " << w << "\n";
  if (cli.has("json"))
    std::cout << benchmarkJson(run).dump(2) << "\n";
  else
    std::cout << benchmarkSummary(run);
  return kOk;
}

const RegisterCommand kRegister({"benchmark", "C-UIO, R-UIO (and baselines) on the same noisy runs -> tables",
                                 kUsage, run, {{"trials", "--trials"}}});

}  // namespace
}  // namespace reset_uio::tools
