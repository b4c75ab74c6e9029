#include "reset_uio/core/config_io.h"

#include <cstdio>
#include <fstream>

#include "reset_uio/core/errors.h"
#include "reset_uio/core/reset_observer.h"
#include "reset_uio/core/yaml_fields.h"

namespace reset_uio {

namespace {

LinearSystem readPlant(const YAML::Node& node, const std::string& path) {
  LinearSystem sys;
  sys.A = readMatrix(node, "A", path);
  const long n = sys.A.rows();
  if (n < 1 || sys.A.cols() != n)
    throw Error(ErrorKind::kSize, path.empty() ? "A" : path + "/A",
                "must be square n x n, got " + std::to_string(sys.A.rows()) + "x" +
                    std::to_string(sys.A.cols()));
  sys.B = readMatrix(node, "B", path, n);
  sys.C = readMatrix(node, "C", path, -1, n);
  sys.D = readMatrix(node, "D", path, n);
  sys.validate();
  return sys;
}

// declared_sigma: the plant's top-level noise_sigma, the optimal gain's noise unless
// uio/gain sets its own (one declaration of the sensor noise for the whole design).
GainSpec readGain(const YAML::Node& uio, int n, int p, double declared_sigma) {
  GainSpec gain;
  const YAML::Node node = uio.IsMap() ? uio["gain"] : YAML::Node();
  if (!node.IsDefined() || node.IsNull()) return gain;  // LQR with identity weights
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
    const YAML::Node box = requireKey(node, "initial_state_box", "uio/gain");  // W₀'s box of x(0)
    gain.initial_lower = readVector(box, "lower", "uio/gain/initial_state_box", n);
    gain.initial_upper = readVector(box, "upper", "uio/gain/initial_state_box", n);
    if (node["x_hat0"]) gain.x_hat0 = readVector(node, "x_hat0", "uio/gain", n);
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

}  // namespace

PlantConfig parsePlantConfig(const YAML::Node& root) {
  if (!root.IsMap()) throw Error(ErrorKind::kConfig, "<root>", "the plant file must be a mapping");
  PlantConfig cfg;
  cfg.root = root;
  cfg.sys = readPlant(root, "");
  const YAML::Node uio = root["uio"];
  cfg.Y = (uio.IsMap() && uio["Y"]) ? readMatrix(uio, "Y", "uio", cfg.sys.n(), cfg.sys.p())
                                    : Matrix::Zero(cfg.sys.n(), cfg.sys.p());
  const double declared_sigma = readDouble(root, "noise_sigma", "", 0.0);
  cfg.gain = readGain(uio, cfg.sys.n(), cfg.sys.p(), declared_sigma);
  return cfg;
}

PlantConfig loadPlantConfig(const std::string& path) { return parsePlantConfig(loadYamlFile(path)); }

ObserverConfig parseObserverConfig(const YAML::Node& root) {
  if (!root.IsMap()) throw Error(ErrorKind::kConfig, "<root>", "the observer file must be a mapping");
  ObserverConfig cfg;
  cfg.plant = readPlant(requireKey(root, "plant", ""), "plant");
  const long n = cfg.plant.n(), p = cfg.plant.p(), q = cfg.plant.q();
  const YAML::Node uio = requireKey(root, "uio", "");
  cfg.cuio.E = readMatrix(uio, "E", "uio", n, p);
  cfg.cuio.M = readMatrix(uio, "M", "uio", n, n);
  cfg.cuio.N = readMatrix(uio, "N", "uio", n, n);
  cfg.cuio.G = readMatrix(uio, "G", "uio", n, q);
  cfg.cuio.L = readMatrix(uio, "L", "uio", n, p);
  cfg.cuio.K = uio["K"] ? readMatrix(uio, "K", "uio", n, p) : Matrix();
  cfg.cuio.Y = uio["Y"] ? readMatrix(uio, "Y", "uio", n, p) : Matrix();
  const YAML::Node reset = requireKey(root, "reset", "");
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
  cfg.noise_sigma = readDouble(root, "noise_sigma", "", 0.0);
  cfg.validate();
  return cfg;
}

ObserverConfig loadObserverConfig(const std::string& path) {
  return parseObserverConfig(loadYamlFile(path));
}

std::string observerConfigToYaml(const ObserverConfig& cfg) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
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
  if (cfg.noise_sigma > 0.0) out << YAML::Key << "noise_sigma" << YAML::Value << cfg.noise_sigma;
  if (!cfg.notes.empty()) {
    out << YAML::Key << "notes" << YAML::Value << YAML::BeginMap;
    for (const auto& [key, value] : cfg.notes) out << YAML::Key << key << YAML::Value << value;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream file(tmp, std::ios::trunc);
    if (!file) throw Error(ErrorKind::kIo, path, "cannot write the file");
    file << text;
    file.flush();
    if (!file) {
      std::remove(tmp.c_str());
      throw Error(ErrorKind::kIo, path, "write failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw Error(ErrorKind::kIo, path, "cannot replace the file");
  }
}

void writeObserverConfig(const ObserverConfig& config, const std::string& path) {
  config.validate();
  writeFileAtomically(path, observerConfigToYaml(config));
}

}  // namespace reset_uio
