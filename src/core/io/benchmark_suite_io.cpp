#include "reset_uio/core/io/benchmark_suite_io.h"

#include <cmath>
#include <filesystem>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/io/design_options_io.h"
#include "reset_uio/core/io/signal_io.h"
#include "reset_uio/core/io/yaml_fields.h"

namespace reset_uio {

BenchmarkSignal parseBenchmarkSignal(const std::string& name, const YAML::Node& spec, long m,
                                     const std::string& path) {
  BenchmarkSignal signal{name, spec, {}};
  const auto add = [&](const YAML::Node& node, const std::string& where) {
    signal.parts.push_back(parseSignalGenerator(node, where, static_cast<int>(m)));
  };
  if (spec.IsSequence()) {
    if (spec.size() == 0) throw Error(ErrorKind::kConfig, path, "an empty list (a list is the sum of its signals)");
    for (size_t i = 0; i < spec.size(); ++i) add(spec[i], path + "/" + std::to_string(i + 1));
  } else {
    if (!spec.IsMap()) throw Error(ErrorKind::kConfig, path, "expected a signal {type: ...} or a list of them");
    add(spec, path);
  }
  return signal;
}

namespace {

// The suite file's keys (a typo must not silently fall back to a default).
const KnownKeys kSuiteKeys = {"trials", "seed", "noise_sigmas", "x_hat0", "plants"};
const KnownKeys kSuitePlantKeys = {"name",   "plant",     "observer", "sampled_observer", "noise_free_observer",
                                   "sample_rate", "t_end",  "transient", "x_hat0",   "signals"};

}  // namespace

BenchmarkSuite loadBenchmarkSuite(const std::string& path) {
  namespace fs = std::filesystem;
  const YAML::Node root = loadYamlFile(path);
  if (!root.IsMap()) throw Error(ErrorKind::kConfig, path, "expected a mapping with a plants: list");
  rejectUnknownKeys(root, "", kSuiteKeys);
  BenchmarkSuite suite;
  BenchmarkOptions& o = suite.options;
  o.trials = readInt(root, "trials", "", o.trials);
  const double seed = readDouble(root, "seed", "", 1.0);
  if (!(seed >= 0.0 && seed == std::floor(seed) && seed < 9.0e15))
    throw Error(ErrorKind::kConfig, "seed", "expected an integer >= 0");
  o.seed = static_cast<std::uint64_t>(seed);
  if (root["noise_sigmas"].IsDefined()) o.noise_sigmas = readDoubleList(root, "noise_sigmas", "");
  o.validate();
  const InitialEstimate suite_start =
      benchmarkStartFromString(readString(root, "x_hat0", "", "from_output"), "x_hat0");
  const YAML::Node plants = requireKey(root, "plants", "");
  if (!plants.IsSequence() || plants.size() == 0)
    throw Error(ErrorKind::kConfig, "plants", "expected a non-empty list of plants");
  const fs::path dir = fs::path(path).parent_path();
  const auto resolve = [&](const std::string& file) { return (dir / file).lexically_normal().string(); };
  for (size_t i = 0; i < plants.size(); ++i) {
    const YAML::Node node = plants[i];
    const std::string where = "plants/" + std::to_string(i + 1);
    if (!node.IsMap()) throw Error(ErrorKind::kConfig, where, "expected a mapping");
    rejectUnknownKeys(node, where, kSuitePlantKeys);
    BenchmarkPlant p;
    p.name = readString(node, "name", where, "");
    if (p.name.empty()) throw Error(ErrorKind::kConfig, where + "/name", "missing");
    for (const BenchmarkPlant& other : suite.plants)
      if (other.name == p.name) throw Error(ErrorKind::kConfig, where + "/name", "'" + p.name + "' twice");
    if (!node["plant"]) throw Error(ErrorKind::kConfig, where + "/plant", "missing (the plant YAML)");
    if (!node["observer"]) throw Error(ErrorKind::kConfig, where + "/observer", "missing (design's observer YAML)");
    const std::string plant_file = resolve(readString(node, "plant", where, ""));
    const std::string observer_file = resolve(readString(node, "observer", where, ""));
    p.plant_file = plant_file;
    p.observer_file = observer_file;
    p.observer = loadObserverConfig(observer_file);
    const YAML::Node plant_root = loadYamlFile(plant_file);
    const PlantConfig plant = parsePlantConfig(plant_root, UnknownKeys::kReject);  // as loadPlantConfig
    // Sizes first: Eigen's == on matrices of different sizes is an assertion (and reads past
    // the smaller one without NDEBUG's check).
    const auto same = [](const Matrix& a, const Matrix& b) {
      return a.rows() == b.rows() && a.cols() == b.cols() && a == b;
    };
    const auto designedFor = [&](const ObserverConfig& o, const std::string& key, const std::string& file) {
      if (!same(plant.sys.A, o.plant.A) || !same(plant.sys.C, o.plant.C) || !same(plant.sys.D, o.plant.D))
        throw Error(ErrorKind::kConfig, where + "/" + key,
                    file + " was not designed for " + plant_file + " (A, C or D differ)");
    };
    designedFor(p.observer, "observer", observer_file);
    for (const char* key : {"sampled_observer", "noise_free_observer"}) {  // the sampled columns' designs
      if (!node[key]) continue;
      const std::string file = resolve(readString(node, key, where, ""));
      const bool sampled = std::string(key) == "sampled_observer";
      (sampled ? p.sampled_observer_file : p.noise_free_observer_file) = file;
      (sampled ? p.sampled_observer : p.noise_free_observer) = loadObserverConfig(file);
      designedFor(sampled ? *p.sampled_observer : *p.noise_free_observer, key, file);
    }
    if (p.noise_free_observer && !p.sampled_observer)
      throw Error(ErrorKind::kConfig, where + "/sampled_observer", "missing: noise_free_observer is the noise-free "
                  "companion of a sampled_observer");
    p.monte_carlo = parseMonteCarloSection(plant_root, plant.sys.C);
    const SamplingOptions declared = parseSamplingKeys(plant_root);
    p.sample_rate = readPositive(node, "sample_rate", where, declared.sampled() ? declared.sample_rate : 100.0);
    p.t_end = readPositive(node, "t_end", where, p.t_end);
    p.transient = readPositive(node, "transient", where, p.transient);
    p.x_hat0_mode = node["x_hat0"].IsDefined()
                        ? benchmarkStartFromString(readString(node, "x_hat0", where, ""), where + "/x_hat0")
                        : suite_start;
    const YAML::Node signals = requireKey(node, "signals", where);
    if (!signals.IsMap() || signals.size() == 0)
      throw Error(ErrorKind::kConfig, where + "/signals", "expected a mapping NAME: SIGNAL (at least one)");
    for (const auto& entry : signals) {
      const std::string name = entry.first.as<std::string>();
      p.signals.push_back(parseBenchmarkSignal(name, entry.second, p.observer.plant.m(),
                                               "plants/" + p.name + "/signals/" + name));
    }
    p.validate();
    suite.plants.push_back(std::move(p));
  }
  return suite;
}

}  // namespace reset_uio
