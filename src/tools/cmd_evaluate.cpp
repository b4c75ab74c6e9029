// ruio_design evaluate OBSERVER.yaml [--trials=N] [--seed=S] [--law=L|all] [--json]:
// Table performance-index-percent for one or all reset laws, by Monte Carlo.
#include <iostream>

#include "cli_args.h"
#include "command.h"
#include "monte_carlo_output.h"
#include "progress_bar.h"
#include "output_format.h"
#include "sampling_flags.h"
#include "start_flags.h"
#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/io/design_options_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/io/yaml_fields.h"

namespace reset_uio::tools {
namespace {

const char* kUsage =
    "usage: ruio_design evaluate OBSERVER.yaml [--trials=N] [--seed=S] [--law=L|all]\n"
    "                            [--epsilon=E] [--half-width=W] [--rearm=immediate|fresh]\n"
    "                            [--jobs=J] [--sample-rate=HZ [--noise-sigma=S] [--noise-seed=N]\n"
    "                            [--transient=T] [--reset-floor=V] [--kalman=none|augmented|gdm|both]\n"
    "                            [--q-v=Q]] [--u=SIGNAL] [--v=SIGNAL]\n"
    "                            [--xhat0=from_output|X] [--slab-k=K]\n"
    "                            [--json] [--quiet]\n\n"
    "Monte Carlo of the R-UIO against its C-UIO (Table performance-index-percent): N trials\n"
    "(default 1000, seed 1) with x(0) ~ U[-20, 20]^n, x_hat(0) = 0, the unmeasured states'\n"
    "interval = true value +- W (default 5), law L (1..4, default 1; 'all' = 1..4), epsilon E\n"
    "(default 0.005). Prints the improvement bands 0-20 ... 80-100 % of ||e||2 and of the 2 %\n"
    "settling time, their averages and the share of runs that got worse by more than 1 %.\n"
    "--rearm=fresh re-arms tau_k only on a fresh entry into the law's set (law 3 chatters,\n"
    "~7600 resets per run, with the default immediate rule, and takes minutes).\n"
    "--json: {\"laws\": [{\"law\", \"avg_l2_improvement\", \"avg_ts_improvement\", \"l2_bands\",\n"
    "\"ts_bands\", \"worse_share\", ...}]} (percent).\n"
    "--sample-rate=HZ: every trial runs the node's sampled path (see simulate --help), y +\n"
    "white noise of std S (--noise-sigma), trial k seeded --noise-seed + k (default 1), the\n"
    "auto reset floor in force (--reset-floor=V: V_floor instead, 0 = off); the observer\n"
    "file's top-level keys sample_rate (Hz) and noise_sigma (units of y), or without them its\n"
    "notes (design writes them there), give the defaults. --json then appends per\n"
    "law \"avg_transient_l2_baseline\", \"avg_transient_l2_reset\" (||e||2 over [0, T],\n"
    "--transient, default 10 s), \"avg_steady_rms_baseline\", \"avg_steady_rms_reset\" (RMS of\n"
    "||e|| over t > T), the table a line per law. --noise-sigma > 0 needs a sample rate.\n"
    "--kalman (sampled only, default both; --q-v as in simulate --help): the Kalman baselines\n"
    "on every trial's samples, their averages printed beside (--json: \"avg_transient_l2_kalman\",\n"
    "\"avg_steady_rms_kalman\", \"avg_transient_l2_gdm\", \"avg_steady_rms_gdm\"; doc/kalman.md).\n"
    "--u, --v: the known / unknown input of every trial (default 0), as in simulate --help.\n"
    "--xhat0=from_output: x_hat(0) and the vertex set from y(0) (see simulate --help) with the\n"
    "honest box, the x(0) box [-20, 20]^n itself (the per-trial box is centred on the truth, so\n"
    "from y(0) it would start the observer at x(0)); --slab-k=K (default 3) widens the face\n"
    "to |C x - y(0)| <= K S with noise. --xhat0=X: x_hat(0) = X in every trial. The default\n"
    "x_hat(0) = 0 is the paper's protocol (its Tables feas-sol and performance-index-percent).\n"
    "Exit codes: 0 ok, 2 bad arguments, 3 malformed observer file, 4 I/O error.\n";

int run(const std::vector<std::string>& args) {
  std::set<std::string> value_flags = {"trials", "seed", "law", "epsilon", "half-width", "jobs", "rearm"};
  value_flags.insert(std::begin(kSamplingFlags), std::end(kSamplingFlags));
  value_flags.insert(std::begin(kKalmanFlags), std::end(kKalmanFlags));
  value_flags.insert(std::begin(kStartFlags), std::end(kStartFlags));
  const CliArgs cli(args, value_flags, {"json", "quiet"});
  const std::string path = cli.positional(0, "OBSERVER.yaml");
  const ObserverConfig config = loadObserverConfig(path);
  MonteCarloOptions o;
  o.sampling = samplingFromFlags(cli, parseSamplingKeys(loadYamlFile(path)));
  o.sampling.kalman = kalmanFromFlags(cli, o.sampling.sampled() ? KalmanMode::kBoth : KalmanMode::kNone);
  o.sampling.validate();  // --kalman without a sample rate
  if (cli.has("u")) o.make_u = signalFromFlag(cli.get("u", ""), "u", config.plant.q());
  if (cli.has("v")) o.make_v = signalFromFlag(cli.get("v", ""), "v", config.plant.m());
  // trials, epsilon, half width and jobs are checked by MonteCarloOptions::validate (kFlags).
  o.trials = static_cast<int>(cli.getInt("trials", o.trials));
  o.seed = static_cast<std::uint64_t>(cli.getInt("seed", static_cast<long>(o.seed), 0));
  o.supervisor.epsilon = cli.getDouble("epsilon", o.supervisor.epsilon);
  o.half_width = cli.getDouble("half-width", o.half_width);
  o.jobs = static_cast<int>(cli.getInt("jobs", 2));
  const StartFlags start = startFromFlags(cli);  // default: the paper's x_hat(0) = 0
  o.x_hat0_mode = start.mode.value_or(o.x_hat0_mode);
  o.x_hat0 = start.x_hat0;
  o.slab_k = start.slab_k.value_or(o.slab_k);
  const std::string rearm = cli.get("rearm", "immediate");
  if (rearm == "fresh") o.supervisor.rearm = TauRearm::kFreshEntry;
  else if (rearm != "immediate") throw UsageError("--rearm must be immediate or fresh");
  std::vector<int> laws;
  if (cli.get("law", "") == "all") {
    for (int l = kFirstResetLaw; l <= kLastResetLaw; ++l) laws.push_back(l);
  } else {
    laws = {static_cast<int>(cli.getInt("law", static_cast<long>(o.supervisor.law), kFirstResetLaw, kLastResetLaw))};
  }
  std::vector<MonteCarloSummary> summaries;
  for (int l : laws) {
    o.supervisor.law = resetLawFromInt(l);
    ProgressBar bar("Monte Carlo, law " + std::to_string(l), cli.has("quiet"));
    summaries.push_back(runMonteCarlo(config, o, [&](int done, int total) {
      bar.update(static_cast<size_t>(done), static_cast<size_t>(total));
    }));
    bar.finish();
  }
  if (cli.has("json")) {
    nlohmann::json out;
    out["trials"] = o.trials;
    out["seed"] = o.seed;
    out["x_hat0"] = o.x_hat0_mode == InitialEstimate::kFromOutput ? nlohmann::json(toString(o.x_hat0_mode))
                    : o.x_hat0.size()                              ? toJson(o.x_hat0)
                                                                   : toJson(Vector(Vector::Zero(config.plant.n())));
    out["laws"] = nlohmann::json::array();
    for (const auto& s : summaries) out["laws"].push_back(toJson(s));
    std::cout << out.dump(2) << "\n";
    return kOk;
  }
  std::cout << "Monte Carlo: " << o.trials << " trials, seed " << o.seed << ", x(0) ~ U[-20, 20]^"
            << config.plant.n() << ", "
            << (o.x_hat0_mode == InitialEstimate::kFromOutput ? std::string("x_hat(0) from y(0) (box = the x(0) box)")
                : o.x_hat0.size() ? "x_hat(0) = " + toJson(o.x_hat0).dump()
                                  : std::string("x_hat(0) = 0"));
  if (o.x_hat0_mode == InitialEstimate::kGiven) std::cout << ", half width " << o.half_width;
  std::cout << ", epsilon "
            << o.supervisor.epsilon << " (improvement = 100 (C-UIO - R-UIO) / C-UIO, percent)\n";
  printPerformanceHeader(std::cout);
  for (const auto& s : summaries) printPerformanceRow(std::cout, s);
  for (const auto& s : summaries)
    std::cout << "law " << static_cast<int>(s.law) << ": " << describe(s.law) << "; mean ||e||2 "
              << s.avg_l2_baseline << " -> " << s.avg_l2_reset << ", mean T_s " << s.avg_ts_baseline
              << " -> " << s.avg_ts_reset << " s, " << s.avg_resets << " resets per run\n";
  for (const auto& s : summaries)
    if (s.sampled)
      std::cout << "law " << static_cast<int>(s.law) << " sampled at " << o.sampling.sample_rate
                << " Hz, noise sigma " << o.sampling.noise_sigma << ": mean ||e||2 over [0, "
                << o.sampling.transient << "] s " << s.avg_transient_l2_baseline << " -> "
                << s.avg_transient_l2_reset << ", mean steady RMS ||e|| " << s.avg_steady_rms_baseline
                << " -> " << s.avg_steady_rms_reset << " (C-UIO -> R-UIO)\n";
  for (const auto& s : summaries)
    if (s.kalman || s.gdm) {
      std::cout << "law " << static_cast<int>(s.law) << " Kalman baselines (q_v " << o.sampling.kalman.q_v << "):";
      if (s.kalman)
        std::cout << " augmented mean ||e||2 over [0, " << o.sampling.transient << "] s "
                  << s.avg_transient_l2_kalman << ", mean steady RMS " << s.avg_steady_rms_kalman << ";";
      if (s.gdm)
        std::cout << " Gillijns-De Moor " << s.avg_transient_l2_gdm << ", " << s.avg_steady_rms_gdm;
      std::cout << "\n";
    }
  return kOk;
}

const RegisterCommand kRegister({"evaluate", "Monte Carlo table of an observer for reset laws 1-4",
                                 kUsage, run,
                                 {{"monte_carlo/trials", "--trials"}, {"monte_carlo/half_width", "--half-width"},
                                  {"epsilon", "--epsilon"}, {"jobs", "--jobs"},
                                  {"monte_carlo/x_hat0", "--xhat0"}, {"monte_carlo/slab_k", "--slab-k"},
                                  {"sample_rate", "--sample-rate"}, {"noise_sigma", "--noise-sigma"},
                                  {"transient", "--transient"},
                                  {"reset_floor", "--reset-floor"}, {"kalman", "--kalman"},
                                  {"q_v", "--q-v"}}});

}  // namespace
}  // namespace reset_uio::tools
