#include "reset_uio/core/io/config_io.h"

#include <cmath>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/observer/reset_observer.h"
#include "reset_uio/core/io/yaml_fields.h"

namespace reset_uio {

namespace {

// The keys of each section (rejectUnknownKeys): extend the table when a reader learns a key.
// plant.yaml: the top level also holds the sections and sampling keys parseDesignOptions
// reads (design_options_io.cpp).
const KnownKeys kPlantFileKeys = {"A", "B", "C", "D", "uio", "lmi", "monte_carlo", "sample_rate", "noise_sigma"};
const KnownKeys kPlantUioKeys = {"Y", "gain", "domain", "sample_jitter"};
const KnownKeys kGainKeys = {"method", "Q", "R", "K", "weight", "noise_sigma", "initial_state_box",
                             "x_hat0", "initial_set"};
const KnownKeys kBoxKeys = {"lower", "upper"};
// observer.yaml (observerConfigToYaml writes these; notes: is free-form).
const KnownKeys kObserverFileKeys = {"domain", "plant", "uio", "reset", "notes", "sample_rate", "sample_jitter",
                                     "noise_sigma"};
const KnownKeys kSystemKeys = {"A", "B", "C", "D"};
const KnownKeys kObserverUioKeys = {"Y", "E", "M", "K", "N", "G", "L"};
const KnownKeys kResetKeys = {"P", "F", "A_R", "H", "lambda_f", "lambda_j", "tau_j", "margin"};

// uio/gain/initial_state_box {lower, upper} (n entries each): the gain's box of x(0).
void readGainBox(const YAML::Node& box, long n, UnknownKeys unknown, Vector* lower, Vector* upper) {
  checkKeys(box, "uio/gain/initial_state_box", kBoxKeys, unknown);
  *lower = readVector(box, "lower", "uio/gain/initial_state_box", n);
  *upper = readVector(box, "upper", "uio/gain/initial_state_box", n);
}

// declared_sigma: the plant's top-level noise_sigma, the optimal gain's noise unless
// uio/gain sets its own (one declaration of the sensor noise for the whole design).
GainSpec readGain(const YAML::Node& uio, int n, int p, double declared_sigma, UnknownKeys unknown) {
  GainSpec gain;
  const YAML::Node node = uio["gain"];
  if (!node.IsDefined() || node.IsNull()) return gain;  // LQR with identity weights
  if (!node.IsMap()) throw Error(ErrorKind::kConfig, "uio/gain", "expected a mapping {method, ...}");
  checkKeys(node, "uio/gain", kGainKeys, unknown);
  if (node["initial_state_box"].IsDefined())  // W₀'s box of x(0): optimal's, and cmd_gain's for any method
    readGainBox(node["initial_state_box"], n, unknown, &gain.initial_lower, &gain.initial_upper);
  if (node["x_hat0"]) gain.x_hat0 = readVector(node, "x_hat0", "uio/gain", n);
  const std::string method = readString(node, "method", "uio/gain", node["K"] ? "given" : "lqr");
  if (method == "lqr") {
    gain.method = GainSpec::Method::kLqr;
    if (node["Q"]) gain.Q = readMatrix(node, "Q", "uio/gain", n, n);
    if (node["R"]) gain.R = readMatrix(node, "R", "uio/gain", p, p);
  } else if (method == "given") {
    gain.method = GainSpec::Method::kGiven;
    gain.K = readMatrix(node, "K", "uio/gain", n, p);
  } else if (method == "optimal") {
    gain.method = GainSpec::Method::kOptimal;
    gain.weight = readDouble(node, "weight", "uio/gain", gain.weight);
    gain.noise_sigma = readDouble(node, "noise_sigma", "uio/gain", declared_sigma);
    requireKey(node, "initial_state_box", "uio/gain");  // W₀'s box of x(0), read above
    const std::string set = readString(node, "initial_set", "uio/gain", "uniform");
    if (set != "uniform" && set != "vertices")
      throw Error(ErrorKind::kConfig, "uio/gain/initial_set",
                  "must be uniform or vertices (got '" + set + "')");
    gain.initial_vertices = set == "vertices";
  } else {
    throw Error(ErrorKind::kConfig, "uio/gain/method",
                "must be lqr, given or optimal (got '" + method + "')");
  }
  return gain;
}

// uio/gain/noise_sigma of a discrete design: σ or [σ_1 .. σ_p] (each ≥ 0), default the plant's.
Vector readDiscreteSigma(const YAML::Node& node, long p, double declared_sigma) {
  const YAML::Node sigma = node.IsMap() ? node["noise_sigma"] : YAML::Node();
  const Vector s = sigma.IsDefined() && sigma.IsSequence()
                       ? readVector(node, "noise_sigma", "uio/gain", p)
                       : Vector::Constant(1, sigma.IsDefined() ? readDouble(node, "noise_sigma", "uio/gain") : declared_sigma);
  for (long j = 0; j < s.size(); ++j)
    if (!(s(j) >= 0.0) || !std::isfinite(s(j)))
      throw Error(ErrorKind::kConfig, "uio/gain/noise_sigma", "every sigma must be finite and >= 0 (units of y)");
  return s;
}

// uio/gain of a discrete design (uio/domain: discrete): lqr {Q, R}, given {K}, min_variance
// {noise_sigma: σ or [σ_1 .. σ_p], default the plant's noise_sigma}, deadbeat, or optimal
// {weight, noise_sigma, initial_state_box, x_hat0} (Opt-gain_d). Without a
// method: min_variance when a σ is declared, deadbeat otherwise (noise-free data).
DiscreteGainSpec readDiscreteGain(const YAML::Node& uio, long n, long p, double declared_sigma,
                                  UnknownKeys unknown) {
  DiscreteGainSpec gain;
  const YAML::Node node = uio["gain"];
  const bool given = node.IsDefined() && node.IsMap() && node["K"].IsDefined();
  const std::string fallback = given ? "given" : declared_sigma > 0.0 ? "min_variance" : "deadbeat";
  if (node.IsDefined() && !node.IsNull() && !node.IsMap())
    throw Error(ErrorKind::kConfig, "uio/gain", "expected a mapping {method, ...}");
  if (node.IsMap()) checkKeys(node, "uio/gain", kGainKeys, unknown);
  const std::string method = node.IsMap() ? readString(node, "method", "uio/gain", fallback) : fallback;
  if (method == "lqr") {
    gain.method = DiscreteGainSpec::Method::kLqr;
    if (node["Q"]) gain.Q = readMatrix(node, "Q", "uio/gain", n, n);
    if (node["R"]) gain.R = readMatrix(node, "R", "uio/gain", p, p);
  } else if (method == "given") {
    gain.method = DiscreteGainSpec::Method::kGiven;
    gain.K = readMatrix(node, "K", "uio/gain", n, p);
  } else if (method == "min_variance") {
    gain.method = DiscreteGainSpec::Method::kMinVariance;
    gain.noise_sigma = readDiscreteSigma(node, p, declared_sigma);
    if (!(gain.noise_sigma.minCoeff() > 0.0))
      throw Error(ErrorKind::kConfig, "uio/gain/noise_sigma",
                  "method min_variance needs the sensor noise: uio/gain/noise_sigma or the plant's "
                  "noise_sigma > 0 (deadbeat is the noise-free gain)");
  } else if (method == "deadbeat") {
    gain.method = DiscreteGainSpec::Method::kDeadbeat;
  } else if (method == "optimal") {  // (Opt-gain_d): W₀ of the box about x_hat0 (default 0)
    gain.method = DiscreteGainSpec::Method::kOptimal;
    gain.noise_sigma = readDiscreteSigma(node, p, declared_sigma);
    gain.weight = readDouble(node, "weight", "uio/gain", gain.weight);
    readGainBox(requireKey(node, "initial_state_box", "uio/gain"), n, unknown, &gain.initial_lower,
                &gain.initial_upper);
    if (node["x_hat0"]) gain.x_hat0 = readVector(node, "x_hat0", "uio/gain", n);
  } else {
    throw Error(ErrorKind::kConfig, "uio/gain/method",
                "for uio/domain: discrete must be lqr, given, min_variance, deadbeat or optimal (got '" + method + "')");
  }
  return gain;
}

}  // namespace

LinearSystem parseLinearSystem(const YAML::Node& node, const std::string& path) {
  LinearSystem sys;
  sys.A = readMatrix(node, "A", path);
  const long n = sys.A.rows();
  if (n < 1 || sys.A.cols() != n)
    throw Error(ErrorKind::kSize, joinPath(path, "A"),
                "must be square n x n, got " + std::to_string(sys.A.rows()) + "x" +
                    std::to_string(sys.A.cols()));
  sys.B = readMatrix(node, "B", path, n);
  sys.C = readMatrix(node, "C", path, -1, n);
  sys.D = readMatrix(node, "D", path, n);
  sys.validate();
  return sys;
}

PlantConfig parsePlantConfig(const YAML::Node& root, UnknownKeys unknown) {
  if (!root.IsMap()) throw Error(ErrorKind::kConfig, "<root>", "the plant file must be a mapping");
  checkKeys(root, "", kPlantFileKeys, unknown);
  PlantConfig cfg;
  cfg.sys = parseLinearSystem(root, "");
  const YAML::Node uio = root["uio"];
  if (!uio.IsDefined() || uio.IsNull())
    throw Error(ErrorKind::kConfig, "uio",
                "missing: the plant file needs a uio: section {Y, gain} (uio: {} for Y = 0 and "
                "the LQR gain with identity weights)");
  if (!uio.IsMap()) throw Error(ErrorKind::kConfig, "uio", "expected a mapping {Y, gain}");
  checkKeys(uio, "uio", kPlantUioKeys, unknown);
  cfg.Y = uio["Y"] ? readMatrix(uio, "Y", "uio", cfg.sys.n(), cfg.sys.p())
                   : Matrix::Zero(cfg.sys.n(), cfg.sys.p());
  const double declared_sigma = readDouble(root, "noise_sigma", "", 0.0);
  cfg.domain = designDomainFromString(readString(uio, "domain", "uio", "continuous"), "uio/domain");
  if (cfg.domain == DesignDomain::kContinuous) {
    cfg.gain = readGain(uio, cfg.sys.n(), cfg.sys.p(), declared_sigma, unknown);
    return cfg;
  }
  cfg.sample_rate = readDouble(root, "sample_rate", "", 0.0);
  if (!(cfg.sample_rate > 0.0) || !std::isfinite(cfg.sample_rate))
    throw Error(ErrorKind::kConfig, "sample_rate",
                "uio/domain: discrete designs for the plant's sample rate: set sample_rate (Hz, > 0)");
  cfg.sample_jitter = readDouble(uio, "sample_jitter", "uio", 0.0);
  if (!(cfg.sample_jitter >= 0.0 && cfg.sample_jitter < 0.5))
    throw Error(ErrorKind::kConfig, "uio/sample_jitter", "must be in [0, 0.5) (relative to the period)");
  cfg.discrete_gain = readDiscreteGain(uio, cfg.sys.n(), cfg.sys.p(), declared_sigma, unknown);
  cfg.discrete_gain.sample_jitter = cfg.sample_jitter;
  return cfg;
}

PlantConfig loadPlantConfig(const std::string& path) {
  return parsePlantConfig(loadYamlFile(path), UnknownKeys::kReject);
}

ObserverConfig parseObserverConfig(const YAML::Node& root, UnknownKeys unknown) {
  if (!root.IsMap()) throw Error(ErrorKind::kConfig, "<root>", "the observer file must be a mapping");
  checkKeys(root, "", kObserverFileKeys, unknown);
  ObserverConfig cfg;
  const YAML::Node plant = requireKey(root, "plant", "");
  checkKeys(plant, "plant", kSystemKeys, unknown);
  cfg.plant = parseLinearSystem(plant, "plant");
  const long n = cfg.plant.n(), p = cfg.plant.p(), q = cfg.plant.q();
  const YAML::Node uio = requireKey(root, "uio", "");
  checkKeys(uio, "uio", kObserverUioKeys, unknown);
  cfg.cuio.E = readMatrix(uio, "E", "uio", n, p);
  cfg.cuio.M = readMatrix(uio, "M", "uio", n, n);
  cfg.cuio.N = readMatrix(uio, "N", "uio", n, n);
  cfg.cuio.G = readMatrix(uio, "G", "uio", n, q);
  cfg.cuio.L = readMatrix(uio, "L", "uio", n, p);
  cfg.cuio.K = uio["K"] ? readMatrix(uio, "K", "uio", n, p) : Matrix();
  cfg.cuio.Y = uio["Y"] ? readMatrix(uio, "Y", "uio", n, p) : Matrix();
  const YAML::Node reset = requireKey(root, "reset", "");
  checkKeys(reset, "reset", kResetKeys, unknown);
  cfg.reset.P = readMatrix(reset, "P", "reset", n, n);
  cfg.reset.F = readMatrix(reset, "F", "reset", n, n);
  cfg.reset.A_R = readMatrix(reset, "A_R", "reset", n, n);
  cfg.reset.lambda_f = readDouble(reset, "lambda_f", "reset", 0.0);
  cfg.reset.lambda_j = readDouble(reset, "lambda_j", "reset", 0.0);
  cfg.reset.tau_j = readDouble(reset, "tau_j", "reset", 0.0);
  cfg.reset.margin = readDouble(reset, "margin", "reset", 0.0);
  cfg.H = jumpMatrixH(cfg.reset.A_R, cfg.cuio.M);
  if (root["notes"] && root["notes"].IsMap())
    for (const auto& item : root["notes"])
      cfg.notes[item.first.as<std::string>()] = item.second.IsScalar() ? item.second.Scalar() : "";
  cfg.sample_rate = readDouble(root, "sample_rate", "", 0.0);
  cfg.sample_jitter = readDouble(root, "sample_jitter", "", 0.0);
  cfg.noise_sigma = readDouble(root, "noise_sigma", "", 0.0);
  cfg.domain = designDomainFromString(readString(root, "domain", "", "continuous"));
  if (cfg.domain == DesignDomain::kDiscrete && cfg.cuio.K.size() == 0)  // N(h) = M Φ(h) - K C per period
    throw Error(ErrorKind::kConfig, "uio/K", "a discrete design needs its gain K (the map is rebuilt per sample period)");
  cfg.validate();
  return cfg;
}

ObserverConfig loadObserverConfig(const std::string& path) {
  return parseObserverConfig(loadYamlFile(path), UnknownKeys::kReject);
}

std::string observerConfigToYaml(const ObserverConfig& cfg) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  if (cfg.domain != DesignDomain::kContinuous) out << YAML::Key << "domain" << YAML::Value << toString(cfg.domain);
  out << YAML::Key << "plant" << YAML::Value << YAML::BeginMap;
  emitMatrix(out, "A", cfg.plant.A);
  emitMatrix(out, "B", cfg.plant.B);
  emitMatrix(out, "C", cfg.plant.C);
  emitMatrix(out, "D", cfg.plant.D);
  out << YAML::EndMap;
  out << YAML::Key << "uio" << YAML::Value << YAML::BeginMap;
  if (cfg.cuio.Y.size()) emitMatrix(out, "Y", cfg.cuio.Y);
  emitMatrix(out, "E", cfg.cuio.E);
  emitMatrix(out, "M", cfg.cuio.M);
  if (cfg.cuio.K.size()) emitMatrix(out, "K", cfg.cuio.K);
  emitMatrix(out, "N", cfg.cuio.N);
  emitMatrix(out, "G", cfg.cuio.G);
  emitMatrix(out, "L", cfg.cuio.L);
  out << YAML::EndMap;
  out << YAML::Key << "reset" << YAML::Value << YAML::BeginMap;
  emitMatrix(out, "P", cfg.reset.P);
  emitMatrix(out, "F", cfg.reset.F);
  emitMatrix(out, "A_R", cfg.reset.A_R);
  emitMatrix(out, "H", cfg.H);
  out << YAML::Key << "lambda_f" << YAML::Value << cfg.reset.lambda_f;
  out << YAML::Key << "lambda_j" << YAML::Value << cfg.reset.lambda_j;
  out << YAML::Key << "tau_j" << YAML::Value << cfg.reset.tau_j;
  out << YAML::Key << "margin" << YAML::Value << cfg.reset.margin;
  out << YAML::EndMap;
  if (cfg.sample_rate > 0.0) out << YAML::Key << "sample_rate" << YAML::Value << cfg.sample_rate;
  if (cfg.sample_jitter > 0.0) out << YAML::Key << "sample_jitter" << YAML::Value << cfg.sample_jitter;
  if (cfg.noise_sigma > 0.0) out << YAML::Key << "noise_sigma" << YAML::Value << cfg.noise_sigma;
  if (!cfg.notes.empty()) {
    out << YAML::Key << "notes" << YAML::Value << YAML::BeginMap;
    for (const auto& [key, value] : cfg.notes) out << YAML::Key << key << YAML::Value << value;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void writeObserverConfig(const ObserverConfig& config, const std::string& path) {
  config.validate();
  writeFileAtomically(path, observerConfigToYaml(config));
}

}  // namespace reset_uio
