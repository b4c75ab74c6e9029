// ruio_design replay OBSERVER.yaml --samples=CSV: runs the very sample pipeline of the ROS
// node (sample_pipeline.h: held input, estimator, Kalman and diagnosis followers) over
// recorded samples (the offline side of "online = offline"); rows in order, so no u/y wait.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli_args.h"
#include "command.h"
#include "output_format.h"
#include "sampling_flags.h"
#include "start_flags.h"
#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/io/diagnosis_options_io.h"
#include "reset_uio/core/io/estimator_options_io.h"
#include "reset_uio/core/pipeline/sample_pipeline.h"
#include "reset_uio/core/io/yaml_fields.h"

namespace reset_uio::tools {
namespace {

const char* kUsage =
    "usage: ruio_design replay OBSERVER.yaml --samples=CSV [--params=NODE.yaml]\n"
    "         [--law=1..4] [--epsilon=E] [--xhat0=from_output|a,b,..] [--slab-k=K]\n"
    "         [--box-lower=..] [--box-upper=..]\n"
    "         [--rearm=immediate|fresh] [--no-reset] [--max-gap=S] [--json] [--csv=OUT]\n"
    "         [--noise-sigma=S|auto] [--noise-sigma-window=S] [--reset-floor=auto|V]\n"
    "         [--reset-floor-kappa=K] [--min-reset-interval=S] [--kalman=none|augmented|gdm|both]\n"
    "         [--q-v=Q] [--unknown-input-filter=S] [--residual-threshold=auto|T]\n"
    "         [--residual-hold-time=S]\n\n"
    "Runs the sampled R-UIO of reset_uio_node (same SampledEstimator) and its C-UIO baseline\n"
    "over CSV rows  t,u_1..u_q,y_1..y_p  (seconds; u(t) holds from t on; a header line is\n"
    "skipped). Options come from the node's param file (--params: x_hat0, initial_state_box,\n"
    "reset_law, epsilon, ...) and the flags override them; the box is required. x_hat(0)\n"
    "defaults to from_output: at every (re)start from that sample's y, with the vertex set =\n"
    "the box cut by |C x - y| <= K S (K = slab_k, default 3; S = noise_sigma); a list starts\n"
    "from it with the box corners (the paper: --xhat0=0,0,0).\n"
    "Noise-aware supervision: a reset only while max_i V_i > V_floor, V_floor = K trace(P Sigma)\n"
    "(auto; Sigma the C-UIO's error covariance under white noise of std S on each y; S from\n"
    "--noise-sigma, else --params, else the observer file's noise_sigma (design writes it), else 0)\n"
    "or the V given (0 = the paper); none sooner than --min-reset-interval s\n"
    "after the last one. --noise-sigma=auto estimates S online from the C-UIO's residual\n"
    "y - C x_hat once the transient is over (time constant --noise-sigma-window, default 30 s);\n"
    "the auto floor is 0 until the estimate is valid, then follows it, and so do from_output's\n"
    "slab (the whole box until then) and the Kalman baselines' R.\n"
    "Prints the starts (t, x_hat(0), vertex count, note), the resets (k, t since start, V_i\n"
    "before/after, V_i(tau_k)) and the last estimate;\n"
    "--json prints the same as JSON (a reset's stamp = t_0 + t, located inside its interval);\n"
    "--csv=OUT writes per row t,x_hat_1..x_hat_n,x_hat_baseline_1..x_hat_baseline_n,resets,reason\n"
    "(resets: jumps inside the interval; reason: why a sample was rejected or restarted, or none)\n"
    "and, with --noise-sigma=auto, noise_sigma_estimate,reset_floor (0 until the estimate is valid).\n"
    "Every CSV row also has the certified intervals x_lower_1.., x_upper_1.. (R-UIO) and\n"
    "x_lower_baseline_1.., x_upper_baseline_1.. (C-UIO), and the fault-diagnosis outputs of the\n"
    "node (doc/fdi.md): v_hat_1.. (the unknown input over the row's interval; empty until known\n"
    "and where the R-UIO jumped inside the interval),\n"
    "residual_1.. (r = y - C x_hat), residual_threshold and fault (0/1), from the params'\n"
    "unknown_input_filter, residual_threshold, residual_hold_time or the flags of those names;\n"
    "the summary counts the fault alarms.\n"
    "--kalman (default both): the Kalman baselines of the node's ~kalman_estimate and\n"
    "~gdm_estimate on the samples the estimator accepted (augmented-state Kalman filter with\n"
    "v a random walk of intensity Q, --q-v, default 1; Gillijns-De Moor filter), R from\n"
    "--noise-sigma; the CSV then has x_hat_kf_1.., x_hat_gdm_1.., v_hat_gdm_1.. before\n"
    "resets, and --json \"x_hat_kf\", \"x_hat_gdm\", \"v_hat_gdm\" (doc/kalman.md).\n"
    "Exit codes: 0 ok, 2 bad arguments, 3 bad observer file or samples file, 4 I/O error.\n";

struct Row {
  double t;
  Vector u, y;
};

bool isNumber(const std::string& text) {
  std::istringstream in(text);
  double value;
  return static_cast<bool>(in >> value);
}

std::vector<Row> readSamples(const std::string& path, int q, int p) {
  std::ifstream in(path);
  if (!in) throw Error(ErrorKind::kIo, path, "cannot read the file (--samples)");
  std::vector<Row> rows;
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream stream(line);
    for (std::string f; std::getline(stream, f, ',');) fields.push_back(f);
    if (rows.empty() && !fields.empty() && !isNumber(fields[0])) continue;  // header
    if (static_cast<int>(fields.size()) != 1 + q + p)
      throw Error(ErrorKind::kInput, path + ":" + std::to_string(line_no),
                  std::to_string(fields.size()) + " columns, expected 1 + q + p = " +
                      std::to_string(1 + q + p) + " (t, u.., y..)");
    Vector values(fields.size());
    for (size_t i = 0; i < fields.size(); ++i) {
      try {
        values(i) = std::stod(fields[i]);  // "nan"/"inf" parse and are then rejected as samples
      } catch (const std::exception&) {
        throw Error(ErrorKind::kInput, path + ":" + std::to_string(line_no),
                    "column " + std::to_string(i + 1) + " '" + fields[i] + "' is not a number");
      }
    }
    rows.push_back({values(0), values.segment(1, q), values.segment(1 + q, p)});
  }
  return rows;
}

YAML::Node paramsFrom(const CliArgs& cli) {
  return cli.has("params") ? loadYamlFile(cli.get("params", "")) : YAML::Node();
}

// As the node: the params' unknown_input_filter, residual_threshold, ..., then the flags.
DiagnosisOptions diagnosisFrom(const CliArgs& cli) {
  YAML::Node params = paramsFrom(cli);
  if (cli.has("unknown-input-filter")) params["unknown_input_filter"] = cli.getDouble("unknown-input-filter", 0.0);
  if (cli.get("residual-threshold", "") == "auto") params["residual_threshold"] = "auto";
  else if (cli.has("residual-threshold")) params["residual_threshold"] = cli.getDouble("residual-threshold", 0.0);
  if (cli.has("residual-hold-time")) params["residual_hold_time"] = cli.getDouble("residual-hold-time", 0.0);
  return parseDiagnosisOptions(params, cli.has("params") ? cli.get("params", "") : "options");
}

// As the node: the observer file's declared noise_sigma, then --params, then the flags.
EstimatorOptions optionsFrom(const CliArgs& cli, const ObserverConfig& config) {
  const int n = config.plant.n();
  YAML::Node params = paramsFrom(cli);
  if (config.noise_sigma > 0.0 && !params["noise_sigma"]) params["noise_sigma"] = config.noise_sigma;
  auto setVector = [&](const char* flag, const char* key, const char* sub) {
    if (const auto v = cli.getVector(flag)) {
      std::vector<double> entries(v->data(), v->data() + v->size());
      if (sub) params[key][sub] = entries; else params[key] = entries;
    }
  };
  const StartFlags start = startFromFlags(cli);
  if (start.mode == InitialEstimate::kFromOutput) params["x_hat0"] = toString(InitialEstimate::kFromOutput);
  else setVector("xhat0", "x_hat0", nullptr);
  if (start.slab_k) params["slab_k"] = *start.slab_k;
  setVector("box-lower", "initial_state_box", "lower");
  setVector("box-upper", "initial_state_box", "upper");
  if (cli.has("law")) params["reset_law"] = static_cast<int>(cli.getInt("law", 1));
  if (cli.has("epsilon")) params["epsilon"] = cli.getDouble("epsilon", kDefaultEpsilon);
  if (cli.has("max-gap")) params["max_gap"] = cli.getDouble("max-gap", kDefaultMaxGap);
  if (cli.has("rearm")) {
    const std::string rearm = cli.get("rearm", "immediate");
    if (rearm != "immediate" && rearm != "fresh") throw UsageError("--rearm must be immediate or fresh");
    params["rearm_on_fresh_entry"] = rearm == "fresh";
  }
  if (cli.has("no-reset")) params["enable_reset"] = false;
  if (cli.get("noise-sigma", "") == "auto") params["noise_sigma"] = "auto";
  else if (cli.has("noise-sigma")) params["noise_sigma"] = cli.getDouble("noise-sigma", 0.0);
  if (cli.has("noise-sigma-window"))
    params["noise_sigma_window"] = cli.getDouble("noise-sigma-window", kDefaultNoiseSigmaWindow);
  if (cli.has("reset-floor-kappa"))
    params["reset_floor_kappa"] = cli.getDouble("reset-floor-kappa", kDefaultResetFloorKappa);
  if (cli.has("min-reset-interval"))
    params["min_reset_interval"] = cli.getDouble("min-reset-interval", 0.0);
  if (cli.has("reset-floor")) {
    const std::string floor = cli.get("reset-floor", "auto");
    if (floor == "auto") params["reset_floor"] = "auto";
    else params["reset_floor"] = cli.getDouble("reset-floor", 0.0);
  }
  return parseEstimatorOptions(params, n, cli.has("params") ? cli.get("params", "") : "options");
}

nlohmann::json resetJson(const ResetRecord& r, double stamp) {
  return {{"index", r.index}, {"t", r.t}, {"stamp", stamp}, {"V_before", toJson(r.V_before)},
          {"V_after", toJson(r.V_after)}, {"V_tau", toJson(r.V_tau)},
          {"x_hat_before", toJson(r.x_hat_before)}, {"x_hat_after", toJson(r.x_hat_after)}};
}

// The Kalman columns' vectors of one row (those of the filters that are on), in CSV order.
std::vector<const Vector*> kalmanColumns(const KalmanBaselines& kb) {
  std::vector<const Vector*> out;
  if (kb.augmented()) out.push_back(&kb.augmented()->estimate());
  if (kb.gdm()) out.push_back(&kb.gdm()->estimate());
  if (kb.gdm()) out.push_back(&kb.gdm()->unknownInputEstimate());
  return out;
}

void writeEntries(std::ostream& out, const Vector& v) {
  for (long i = 0; i < v.size(); ++i) out << "," << v(i);
}

void writeCsvHeader(std::ostream& out, const SampledEstimator& est, const KalmanBaselines& kalman) {
  const int n = est.n(), m = est.config().plant.m();
  auto block = [&](const char* prefix, int count) {
    for (int i = 1; i <= count; ++i) out << "," << prefix << i;
  };
  out << std::setprecision(17) << "t";
  block("x_hat_", n);
  block("x_hat_baseline_", n);
  block("x_lower_", n);
  block("x_upper_", n);
  block("x_lower_baseline_", n);
  block("x_upper_baseline_", n);
  if (kalman.augmented()) block("x_hat_kf_", n);
  if (kalman.gdm()) {
    block("x_hat_gdm_", n);
    block("v_hat_gdm_", m);
  }
  block("v_hat_", m);
  block("residual_", est.p());
  out << ",residual_threshold,fault,resets,reason";
  if (est.options().noise_sigma_auto) out << ",noise_sigma_estimate,reset_floor";
  out << "\n";
}

// A rejected row repeats the last accepted row's values (its reason says why).
void writeCsvRow(std::ostream& out, double t, const SampledEstimator& est, const KalmanBaselines& kb,
                 const DiagnosisOutputs& fdi, const EstimatorStep& s) {
  out << t;
  writeEntries(out, est.estimate());
  writeEntries(out, est.baselineEstimate());
  const StateInterval reset = est.interval(), baseline = est.baselineInterval();
  for (const Vector* v : {&reset.lower, &reset.upper, &baseline.lower, &baseline.upper}) writeEntries(out, *v);
  for (const Vector* v : kalmanColumns(kb)) writeEntries(out, *v);
  const UnknownInputEstimator& v_hat = fdi.unknownInput();
  // empty where the node publishes none: not yet known, or held (a jump inside the interval)
  if (v_hat.valid() && v_hat.status() == UnknownInputStatus::kUpdated) writeEntries(out, v_hat.estimate());
  else for (int j = 0; j < v_hat.m(); ++j) out << ",";
  writeEntries(out, fdi.hasSample() ? fdi.residual() : Vector::Constant(est.p(), NAN));
  const ResidualStatus& alarm = fdi.detector().status();
  out << "," << alarm.threshold << "," << (alarm.active ? 1 : 0);
  out << "," << s.resets.size() << "," << toString(s.reason);
  if (est.options().noise_sigma_auto) out << "," << est.noiseSigmaEstimate() << "," << est.resetFloor();
  out << "\n";
}

int run(const std::vector<std::string>& args) {
  const CliArgs cli(args, {"samples", "params", "law", "epsilon", "xhat0", "slab-k", "box-lower",
                           "box-upper", "max-gap", "csv", "rearm", "noise-sigma", "reset-floor",
                           "reset-floor-kappa", "min-reset-interval", "noise-sigma-window", "kalman",
                           "q-v", "unknown-input-filter", "residual-threshold", "residual-hold-time"},
                    {"json", "no-reset"});
  const ObserverConfig config = loadObserverConfig(cli.positional(0, "OBSERVER.yaml"));
  if (!cli.has("samples")) throw UsageError("--samples=CSV is required");
  PipelineOptions pipeline_options;  // sync_timeout 0: the rows come in order
  pipeline_options.kalman = kalmanFromFlags(cli, KalmanMode::kBoth);
  pipeline_options.diagnosis = diagnosisFrom(cli);
  SamplePipeline pipeline(config, optionsFrom(cli, config), pipeline_options);
  const SampledEstimator& estimator = pipeline.estimator();
  const KalmanBaselines& kalman = pipeline.kalman();
  const DiagnosisOutputs& diagnosis = *pipeline.diagnosis();
  const std::vector<Row> rows = readSamples(cli.get("samples", ""), estimator.q(), estimator.p());

  std::ofstream csv;
  if (cli.has("csv")) {
    csv.open(cli.get("csv", ""));
    if (!csv) throw Error(ErrorKind::kIo, cli.get("csv", ""), "cannot write the file (--csv)");
    writeCsvHeader(csv, estimator, kalman);
  }
  nlohmann::json resets = nlohmann::json::array(), starts = nlohmann::json::array();
  std::map<std::string, int> rejected;
  int suppressed = 0;  // over the whole run (the estimator's own count restarts with it)
  nlohmann::json valid_at;  // null until σ̂ is valid (auto)
  bool alarm_active = false;
  std::vector<double> alarms;  // t of each rise of the fault alarm
  // Each row's y, after the pipeline's estimator and followers ran on it
  pipeline.setSinks(nullptr, [&](const ProcessedSample& s) {
    const EstimatorStep& step = s.step;
    const double t = s.sample.t;
    const bool was_active = alarm_active;
    alarm_active = diagnosis.detector().status().active;
    if (alarm_active && !was_active) alarms.push_back(t);
    if (step.status == SampleStatus::kRejected) ++rejected[toString(step.reason)];
    suppressed += step.suppressed_by_floor;
    for (const auto& r : step.resets) resets.push_back(resetJson(r, estimator.startTime() + r.t));
    if (step.status == SampleStatus::kInitialized)
      starts.push_back({{"t", t}, {"x_hat0", toJson(estimator.initialSet().x_hat0)},
                        {"vertices", estimator.initialSet().vertices.cols()},
                        {"note", estimator.initialSet().note}});
    if (csv.is_open()) writeCsvRow(csv, t, estimator, kalman, diagnosis, step);
    if (valid_at.is_null() && estimator.noiseSigmaEstimateValid()) valid_at = t;
  });
  for (const Row& row : rows) {  // u(t) holds from t on: pushed before the y of its row
    if (const std::optional<EstimatorStep> bad = pipeline.pushU(row.t, row.u, 0.0)) ++rejected[toString(bad->reason)];
    pipeline.pushY(row.t, row.y, 0.0);
  }
  nlohmann::json out = {{"samples", rows.size()}, {"resets", resets}, {"starts", starts},
                        {"x_hat0_mode", toString(estimator.options().x_hat0_mode)},
                        {"reset_count", estimator.supervisor().resetCount()},
                        {"rejected", rejected}, {"x_hat", toJson(estimator.estimate())},
                        {"x_hat_baseline", toJson(estimator.baselineEstimate())},
                        {"law", static_cast<int>(estimator.options().supervisor.law)},
                        {"epsilon", estimator.options().supervisor.epsilon},
                        {"noise_sigma", estimator.options().noise_sigma},
                        {"reset_floor", estimator.resetFloor()},
                        {"min_reset_interval", estimator.options().supervisor.min_reset_interval},
                        {"suppressed_by_floor", suppressed},
                        {"noise_sigma_auto", estimator.options().noise_sigma_auto},
                        {"fault_alarms", alarms},
                        {"fault_active", diagnosis.detector().status().active},
                        {"kalman", {{"mode", toString(kalman.options().mode)}, {"q_v", kalman.options().q_v}}}};
  if (estimator.options().noise_sigma_auto) {
    out["noise_sigma_estimate"] = estimator.noiseSigmaEstimate();   // 0 until valid
    out["noise_sigma_estimate_valid"] = estimator.noiseSigmaEstimateValid();
    out["noise_sigma_valid_at"] = valid_at;                         // first valid sample's t, or null
  }
  if (kalman.augmented()) out["x_hat_kf"] = toJson(kalman.augmented()->estimate());
  if (kalman.gdm()) out["x_hat_gdm"] = toJson(kalman.gdm()->estimate());
  if (kalman.gdm()) out["v_hat_gdm"] = toJson(kalman.gdm()->unknownInputEstimate());
  if (cli.has("json")) {
    std::cout << out.dump(2) << "\n";
    return kOk;
  }
  std::cout << rows.size() << " samples, " << resets.size() << " resets (law "
            << describe(estimator.options().supervisor.law) << ")\n";
  if (estimator.options().noise_sigma_auto) {
    if (estimator.noiseSigmaEstimateValid())
      std::cout << "  noise sigma (auto) = " << estimator.noiseSigmaEstimate() << ", valid from t = "
                << valid_at.get<double>() << " s\n";
    else
      std::cout << "  noise sigma (auto): no estimate yet (the transient is not over or too few samples)\n";
  }
  if (estimator.resetFloor() > 0.0)
    std::cout << "  reset floor V_floor = " << estimator.resetFloor() << ": " << suppressed
              << " resets suppressed\n";
  for (const auto& r : resets)
    std::cout << "  k=" << r["index"] << " t=" << r["t"] << " s  V_before=" << r["V_before"]
              << " V_after=" << r["V_after"] << " V_tau=" << r["V_tau"] << "\n";
  std::cout << "  fault alarms: " << alarms.size();
  for (const double t : alarms) std::cout << (t == alarms.front() ? " at t = " : ", ") << t;
  std::cout << (diagnosis.detector().status().active ? " (active at the end)" : "") << "\n";
  for (const auto& [reason, count] : rejected) std::cout << "  rejected " << reason << ": " << count << "\n";
  for (const auto& s : starts)
    std::cout << "  start t=" << s["t"] << " s  x_hat(0)=" << s["x_hat0"] << ", " << s["vertices"] << " vertices"
              << (s["note"].get<std::string>().empty() ? "" : "; " + s["note"].get<std::string>()) << "\n";
  std::cout << "x_hat(T) = " << out["x_hat"] << "   baseline x_hat(T) = " << out["x_hat_baseline"] << "\n";
  if (kalman.augmented()) std::cout << "augmented Kalman x_hat(T) = " << out["x_hat_kf"] << "\n";
  if (kalman.gdm())
    std::cout << "Gillijns-De Moor x_hat(T) = " << out["x_hat_gdm"] << "   v_hat = " << out["v_hat_gdm"] << "\n";
  return kOk;
}

const RegisterCommand kRegister({"replay", "run the node's sampled R-UIO over a CSV of samples",
                                 kUsage, run});

}  // namespace
}  // namespace reset_uio::tools
