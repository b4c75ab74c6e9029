// ruio_design simulate OBSERVER.yaml ...: exact hybrid simulation, C-UIO vs R-UIO.
#include <iomanip>
#include <iostream>

#include "cli_args.h"
#include "command.h"
#include "output_format.h"
#include "sampling_flags.h"
#include "trajectory_csv.h"
#include "start_flags.h"
#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/simulation/sampled_simulation.h"
#include "reset_uio/core/simulation/simulator.h"

namespace reset_uio::tools {
namespace {

const char* kUsage =
    "usage: ruio_design simulate OBSERVER.yaml --x0=X --box-lower=LO --box-upper=HI\n"
    "         [--xhat0=from_output|V] [--slab-k=K] [--law=1..4] [--epsilon=E]\n"
    "         [--rearm=immediate|fresh]\n"
    "         [--min-reset-interval=S]\n"
    "         [--t-end=T] [--dt=S] [--settling-threshold=0.02] [--relative-settling]\n"
    "         [--sample-rate=HZ [--noise-sigma=S] [--noise-seed=N] [--transient=T] [--sample-jitter=J]\n"
    "          [--reset-floor=V] [--kalman=none|augmented|gdm|both] [--q-v=Q]]\n"
    "         [--u=SIGNAL] [--v=SIGNAL] [--csv=FILE] [--json]\n\n"
    "Simulates the plant with the C-UIO (baseline) and the R-UIO from the same x(0), exactly:\n"
    "flows by matrix exponential, reset instants located inside a step (the result does not\n"
    "depend on --dt). Vectors are comma lists, e.g. --x0=-5,-5,10. x_hat(0): from_output\n"
    "(the default) takes it from y(0) = C x(0), c + C^+ (y(0) - C c) with c the centre of\n"
    "[LO, HI] (Assumption 1), and the vertex set is the box's face through y(0) (its\n"
    "vertices); --xhat0=V starts from V with the vertex set = the corners of [LO, HI] (the\n"
    "paper: --xhat0=0,0,0). With --sample-rate and noise the face widens to the slab\n"
    "|C x - y(0)| <= K S (--slab-k=K, default 3). --min-reset-interval: no reset sooner\n"
    "than S seconds after the last one (0 = the paper). --json prints\n"
    "{\"baseline\": {\"l2_norm\", \"settling_time\"}, \"reset\": {\"law\", \"epsilon\",\n"
    "\"first_reset_time\", \"l2_norm\", \"settling_time\", \"reset_count\", \"reset_times\"},\n"
    "\"start\": {\"x_hat0_mode\", \"x_hat0\", \"note\"}} (note: why x_hat(0) was moved into the\n"
    "box or the vertex set fell back to the box corners; empty otherwise).\n"
    "--csv writes per step the columns t, x_1..x_n, x_hat_1.., x_hat_baseline_1.., e_1.., V_1..V_Nv,\n"
    "s_1..s_Nv and the vertex errors e_v<j>_<i> (vertex j, component i; all 1-based)\n"
    "(a reset appears as two rows with the same t: before and after the jump).\n"
    "--sample-rate=HZ runs the node's path instead: the plant sampled exactly at HZ (u, v\n"
    "held), y + white Gaussian noise of std S (--noise-sigma, units of y, default 0; seeded by\n"
    "--noise-seed, default 1) fed to the SampledEstimator the node runs, S passed on so the\n"
    "auto reset floor applies (--reset-floor=V sets V_floor instead, 0 = off); the indices\n"
    "are then over the samples (trapezoid rule) and --json adds \"transient_l2\" (||e||2\n"
    "over [0, T], --transient, default 10 s) and \"steady_rms\" (RMS of ||e|| over t > T) to\n"
    "both observers and a \"sampling\" object. --sample-jitter=J (relative, in [0, 0.5)): period k\n"
    "is h(1 + U(-J, J)), the plant stepped exactly over it, the stamps its sums (seeded by\n"
    "--noise-seed): what a discrete design's certificate over sample_jitter is for.\n"
    "--kalman (sampled path only, default both): the Kalman baselines on the same samples,\n"
    "the augmented-state Kalman filter (v a random walk of intensity Q, --q-v, default 1\n"
    "(units of v)^2/s) and the Gillijns-De Moor filter (no model of v; it estimates v too)\n"
    "(doc/kalman.md): their indices are printed beside the C-UIO's and R-UIO's, --json adds\n"
    "\"kalman\": {\"mode\", \"q_v\", \"augmented\", \"gdm\"} (each as \"baseline\"), --csv the\n"
    "columns x_hat_kf_1.., x_hat_gdm_1.., v_hat_gdm_1.. (v over the interval ending at t).\n"
    "--noise-sigma > 0 without --sample-rate is refused (the exact path has no samples).\n"
    "--u, --v: the known / unknown input (default 0), every entry the same scalar signal:\n"
    "constant:VALUE, step:INITIAL,FINAL,TIME, sine:AMPLITUDE,FREQUENCY[,PHASE[,OFFSET]] (Hz,\n"
    "rad), square:(as sine; the sign of that sine) or random_walk:SIGMA[,SEED], e.g.\n"
    "--v=sine:0.5,2,0,0.2.\n"
    "Exit codes: 0 ok, 2 bad arguments, 3 bad observer file, 4 I/O error.\n";

SimulationOptions options(const CliArgs& cli, int q, int m) {
  SimulationOptions o;
  const auto need = [&](const char* flag) {
    auto v = cli.getVector(flag);
    if (!v) throw UsageError(std::string("missing --") + flag);
    return *v;
  };
  o.x0 = need("x0");
  o.box_lower = need("box-lower");
  o.box_upper = need("box-upper");
  const StartFlags start = startFromFlags(cli);
  o.x_hat0_mode = start.mode.value_or(InitialEstimate::kFromOutput);  // user plants: from y(0)
  o.x_hat0 = start.x_hat0;
  o.slab_k = start.slab_k.value_or(o.slab_k);
  o.supervisor.law = resetLawFromInt(static_cast<int>(cli.getInt("law", static_cast<long>(o.supervisor.law))));
  o.supervisor.epsilon = cli.getDouble("epsilon", o.supervisor.epsilon);
  const std::string rearm = cli.get("rearm", "immediate");
  if (rearm != "immediate" && rearm != "fresh") throw UsageError("--rearm must be immediate or fresh");
  o.supervisor.rearm = rearm == "fresh" ? TauRearm::kFreshEntry : TauRearm::kImmediate;
  o.supervisor.min_reset_interval = cli.getDouble("min-reset-interval", 0.0);
  o.t_end = cli.getDouble("t-end", o.t_end);
  o.dt = cli.getDouble("dt", o.dt);
  o.settling.threshold = cli.getDouble("settling-threshold", 0.02);
  o.settling.relative = cli.has("relative-settling");
  o.record = cli.has("csv");
  if (cli.has("u")) o.u = signalFromFlag(cli.get("u", ""), "u", q)();
  if (cli.has("v")) o.v = signalFromFlag(cli.get("v", ""), "v", m)();
  return o;
}

int run(const std::vector<std::string>& args) {
  std::set<std::string> value_flags = {"x0", "box-lower", "box-upper", "law", "epsilon",
                                       "rearm", "t-end", "dt", "settling-threshold", "csv",
                                       "min-reset-interval"};
  value_flags.insert(std::begin(kSamplingFlags), std::end(kSamplingFlags));
  value_flags.insert(std::begin(kKalmanFlags), std::end(kKalmanFlags));
  value_flags.insert(std::begin(kStartFlags), std::end(kStartFlags));
  const CliArgs cli(args, value_flags,
                    {"json", "relative-settling"});
  const std::string path = cli.positional(0, "OBSERVER.yaml");
  const ObserverConfig config = loadObserverConfig(path);
  const SimulationOptions opts = options(cli, config.plant.q(), config.plant.m());
  SamplingOptions samp = samplingFromFlags(cli, SamplingOptions{});
  samp.kalman = kalmanFromFlags(cli, samp.sampled() ? KalmanMode::kBoth : KalmanMode::kNone);
  samp.validate();  // --kalman without a sample rate
  const SimulationResult r = samp.sampled() ? simulateSampled(config, opts, samp) : simulate(config, opts);
  if (cli.has("csv")) writeTrajectoryCsv(cli.get("csv", ""), r, "--csv");
  nlohmann::json times = nlohmann::json::array();
  for (const auto& rec : r.resets) times.push_back(rec.t);
  if (cli.has("json")) {
    nlohmann::json out;
    out["baseline"] = {{"l2_norm", r.baseline.l2_norm}, {"settling_time", r.baseline.settling_time}};
    out["reset"] = {{"law", static_cast<int>(opts.supervisor.law)},
                    {"epsilon", opts.supervisor.epsilon},
                    {"first_reset_time", numberOrNull(r.firstResetTime())},
                    {"l2_norm", r.reset.l2_norm},
                    {"settling_time", r.reset.settling_time},
                    {"reset_count", r.resets.size()},
                    {"reset_times", times}};
    out["start"] = {{"x_hat0_mode", toString(opts.x_hat0_mode)}, {"x_hat0", toJson(r.x_hat0)},
                    {"note", r.start_note}};
    if (samp.sampled()) {  // appended keys; the exact path's JSON is unchanged
      for (auto [key, m] : {std::pair{"baseline", &r.baseline}, std::pair{"reset", &r.reset}}) {
        out[key]["transient_l2"] = m->transient_l2;
        out[key]["steady_rms"] = numberOrNull(m->steady_rms);
      }
      out["sampling"] = {{"sample_rate", samp.sample_rate}, {"noise_sigma", samp.noise_sigma},
                         {"noise_seed", samp.noise_seed}, {"transient", samp.transient},
                         {"sample_jitter", samp.sample_jitter}};
      out["kalman"] = {{"mode", toString(samp.kalman.mode)}, {"q_v", samp.kalman.q_v}};
      for (auto [key, m] : {std::pair{"augmented", &r.kalman}, std::pair{"gdm", &r.gdm}})
        if (*m)
          out["kalman"][key] = {{"l2_norm", (*m)->l2_norm}, {"settling_time", (*m)->settling_time},
                                {"transient_l2", (*m)->transient_l2},
                                {"steady_rms", numberOrNull((*m)->steady_rms)}};
    }
    std::cout << out.dump(2) << "\n";
    return kOk;
  }
  const auto pct = [](double base, double value) { return 100.0 * (base - value) / base; };
  std::cout << std::fixed << std::setprecision(4)
            << "law " << describe(opts.supervisor.law) << ", epsilon " << opts.supervisor.epsilon << "\n"
            << "x_hat(0) = " << toJson(r.x_hat0).dump() << " ("
            << (opts.x_hat0_mode == InitialEstimate::kFromOutput ? "from y(0)" : "given") << ")\n"
            << (r.start_note.empty() ? "" : r.start_note + "\n")
            << "                     C-UIO     R-UIO   improvement\n"
            << "||e||_2           " << std::setw(8) << r.baseline.l2_norm << "  " << std::setw(8)
            << r.reset.l2_norm << "   " << std::setw(7) << std::setprecision(2)
            << pct(r.baseline.l2_norm, r.reset.l2_norm) << " %\n" << std::setprecision(4)
            << "settling time (s) " << std::setw(8) << r.baseline.settling_time << "  " << std::setw(8)
            << r.reset.settling_time << "   " << std::setw(7) << std::setprecision(2)
            << pct(r.baseline.settling_time, r.reset.settling_time) << " %\n" << std::setprecision(4)
            << "first reset (s)         -  " << std::setw(8) << r.firstResetTime() << "\n"
            << "resets: " << r.resets.size();
  for (size_t k = 0; k < r.resets.size() && k < 10; ++k) std::cout << (k ? ", " : " at ") << r.resets[k].t;
  std::cout << (r.resets.size() > 10 ? ", ..." : "") << "\n";
  if (samp.sampled())
    std::cout << "sampled at " << samp.sample_rate << " Hz, noise sigma " << samp.noise_sigma
              << "; ||e||2 over [0, " << samp.transient << "] s: " << r.baseline.transient_l2 << "  "
              << r.reset.transient_l2 << "; steady RMS ||e||: " << r.baseline.steady_rms << "  "
              << r.reset.steady_rms << "\n";
  if (r.kalman || r.gdm)
    std::cout << "Kalman baselines on the same samples (q_v " << samp.kalman.q_v << "):\n";
  for (auto [name, m] : {std::pair{"augmented Kalman", &r.kalman}, std::pair{"Gillijns-De Moor", &r.gdm}})
    if (*m)
      std::cout << "  " << name << ": ||e||_2 " << (*m)->l2_norm << ", ||e||2 over [0, "
                << samp.transient << "] s " << (*m)->transient_l2 << ", steady RMS ||e|| "
                << (*m)->steady_rms << ", settling " << (*m)->settling_time << " s\n";
  return kOk;
}

const RegisterCommand kRegister({"simulate", "exact hybrid simulation, C-UIO vs R-UIO", kUsage, run,
                                 {{"x0", "--x0"}, {"x_hat0", "--xhat0"}, {"slab_k", "--slab-k"}, {"initial_state_box/lower", "--box-lower"},
                                  {"initial_state_box/upper", "--box-upper"}, {"t_end", "--t-end"}, {"dt", "--dt"},
                                  {"law", "--law"}, {"epsilon", "--epsilon"},
                                  {"min_reset_interval", "--min-reset-interval"},
                                  {"sample_rate", "--sample-rate"}, {"noise_sigma", "--noise-sigma"},
                                  {"transient", "--transient"},
                                  {"reset_floor", "--reset-floor"}, {"kalman", "--kalman"},
                                  {"q_v", "--q-v"}}});

}  // namespace
}  // namespace reset_uio::tools
