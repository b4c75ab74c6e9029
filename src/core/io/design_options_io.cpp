#include "reset_uio/core/io/design_options_io.h"

#include <cmath>
#include <string>
#include <vector>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/io/estimator_options_io.h"
#include "reset_uio/core/io/yaml_fields.h"

namespace reset_uio {

namespace {

// The keys of plant.yaml's lmi: section (rejectUnknownKeys; extend when the reader learns one).
// Only plant files hold it, so it is always checked.
const KnownKeys kLmiKeys = {"margin", "sector_samples", "objective", "objective_theta", "grid"};
const KnownKeys kLmiGridKeys = {"lambda_f", "lambda_j", "tau_j"};
const KnownKeys kLmiAxisKeys = {"start", "step", "count"};

std::vector<double> readAxis(const YAML::Node& grid, const std::string& key,
                             const std::vector<double>& fallback) {
  const std::string path = "lmi/grid";
  if (!grid.IsMap() || !grid[key].IsDefined() || grid[key].IsNull()) return fallback;
  const YAML::Node axis = grid[key];
  std::vector<double> values;
  if (axis.IsMap()) {  // {start, step, count}
    const std::string where = path + "/" + key;
    rejectUnknownKeys(axis, where, kLmiAxisKeys);
    const double start = readDouble(axis, "start", where);
    const double step = readDouble(axis, "step", where);
    const int count = readInt(axis, "count", where, -1);
    if (count < 0) throw Error(ErrorKind::kConfig, where + "/count", "missing (expected an integer >= 1)");
    for (int i = 0; i < count; ++i) values.push_back(start + step * i);
  } else if (axis.IsSequence() && axis.size() == 0) {
    values.clear();
  } else {
    values = readDoubleList(grid, key, path);
  }
  if (values.empty())
    throw Error(ErrorKind::kConfig, path + "/" + key, "has no grid point (a grid of zero points)");
  for (double v : values)
    if (!(v > 0.0))
      throw Error(ErrorKind::kConfig, path + "/" + key,
                  "every value must be > 0 (Theorem 1), got " + std::to_string(v));
  if (key == "lambda_j")
    for (double v : values)
      if (v > 1.0)
        throw Error(ErrorKind::kConfig, path + "/lambda_j",
                    "Theorem 1 needs 0 < lambda_j <= 1, got " + std::to_string(v));
  return values;
}

}  // namespace

LmiSection parseLmiSection(const YAML::Node& plant_root) {
  LmiSection section;
  section.grid = defaultLmiGrid();
  if (!plant_root.IsMap() || !plant_root["lmi"].IsDefined() || plant_root["lmi"].IsNull())
    return section;
  const YAML::Node lmi = plant_root["lmi"];
  if (!lmi.IsMap()) throw Error(ErrorKind::kConfig, "lmi", "expected a mapping");
  rejectUnknownKeys(lmi, "lmi", kLmiKeys);
  section.options.margin = readDouble(lmi, "margin", "lmi", section.options.margin);
  section.options.sector_samples = readInt(lmi, "sector_samples", "lmi", section.options.sector_samples);
  section.options.objective =
      lmiObjectiveFromString(readString(lmi, "objective", "lmi", toString(section.options.objective)));
  section.options.objective_theta =
      readDouble(lmi, "objective_theta", "lmi", section.options.objective_theta);
  if (lmi["grid"].IsDefined() && !lmi["grid"].IsNull()) {
    const YAML::Node grid = lmi["grid"];
    if (!grid.IsMap()) throw Error(ErrorKind::kConfig, "lmi/grid", "expected a mapping with lambda_f, lambda_j, tau_j");
    rejectUnknownKeys(grid, "lmi/grid", kLmiGridKeys);
    section.grid.lambda_f = readAxis(grid, "lambda_f", section.grid.lambda_f);
    section.grid.lambda_j = readAxis(grid, "lambda_j", section.grid.lambda_j);
    section.grid.tau_j = readAxis(grid, "tau_j", section.grid.tau_j);
  }
  section.options.validate();
  return section;
}

namespace {

// The keys of plant.yaml's monte_carlo: section (rejectUnknownKeys; extend when the reader
// learns one). Only plant files hold it, so it is always checked.
const KnownKeys kMonteCarloKeys = {"trials", "seed", "initial_state_box", "half_width", "uncertain",
                                   "t_end", "dt", "epsilon", "law", "x_hat0", "slab_k"};
const KnownKeys kMonteCarloBoxKeys = {"lower", "upper"};

}  // namespace

MonteCarloOptions parseMonteCarloSection(const YAML::Node& root, const Matrix& C) {
  MonteCarloOptions o;
  const long n = C.cols();
  if (!root.IsMap() || !root["monte_carlo"].IsDefined() || root["monte_carlo"].IsNull()) {
    o.validate(static_cast<int>(n));
    return o;
  }
  const YAML::Node mc = root["monte_carlo"];
  const std::string path = "monte_carlo";
  if (!mc.IsMap()) throw Error(ErrorKind::kConfig, path, "expected a mapping");
  rejectUnknownKeys(mc, path, kMonteCarloKeys);
  o.trials = readInt(mc, "trials", path, o.trials);
  const double seed = readDouble(mc, "seed", path, 1.0);
  if (seed < 0 || seed != std::floor(seed)) throw Error(ErrorKind::kConfig, path + "/seed", "expected an integer >= 0");
  o.seed = static_cast<std::uint64_t>(seed);
  if (mc["initial_state_box"].IsDefined() && !mc["initial_state_box"].IsNull()) {
    const YAML::Node box = mc["initial_state_box"];
    const std::string bp = path + "/initial_state_box";
    if (!box.IsMap()) throw Error(ErrorKind::kConfig, bp, "expected {lower: [...], upper: [...]}");
    rejectUnknownKeys(box, bp, kMonteCarloBoxKeys);
    o.box_lower = readVector(box, "lower", bp, n);
    o.box_upper = readVector(box, "upper", bp, n);
  }
  o.half_width = readDouble(mc, "half_width", path, o.half_width);
  if (mc["uncertain"].IsDefined() && !mc["uncertain"].IsNull()) {
    o.uncertain_given = true;
    if (mc["uncertain"].IsSequence() && mc["uncertain"].size() == 0) {
      o.uncertain.clear();
    } else {
      for (double v : readDoubleList(mc, "uncertain", path)) {
        if (v != std::floor(v) || v < 1 || v > static_cast<double>(n))
          throw Error(ErrorKind::kConfig, path + "/uncertain",
                      "state numbers are 1-based in 1.." + std::to_string(n));
        o.uncertain.push_back(static_cast<int>(v) - 1);
      }
    }
  }
  o.t_end = readDouble(mc, "t_end", path, o.t_end);
  o.dt = readDouble(mc, "dt", path, o.dt);
  o.supervisor.epsilon = readDouble(mc, "epsilon", path, o.supervisor.epsilon);
  o.supervisor.law = resetLawFromInt(readInt(mc, "law", path, static_cast<int>(o.supervisor.law)), path + "/law");
  o.x_hat0_mode = readInitialEstimate(mc, "x_hat0", path, n, &o.x_hat0, o.x_hat0_mode);
  o.slab_k = readDouble(mc, "slab_k", path, o.slab_k);
  o.validate(static_cast<int>(n));
  return o;
}

SamplingOptions parseSamplingKeys(const YAML::Node& root) {
  SamplingOptions o;
  if (!root.IsMap()) return o;
  // An observer file written by design carries the plant's keys in its notes.
  const bool top = root["sample_rate"].IsDefined() || root["noise_sigma"].IsDefined();
  const bool in_notes = !top && root["notes"].IsDefined() && root["notes"].IsMap();
  const YAML::Node node = in_notes ? root["notes"] : root;
  const std::string path = in_notes ? "notes" : "";
  if (node["sample_rate"].IsDefined() && !node["sample_rate"].IsNull()) {
    o.sample_rate = readDouble(node, "sample_rate", path);
    if (!(o.sample_rate > 0.0)) throw Error(ErrorKind::kConfig, "sample_rate", "must be a finite rate > 0 (Hz)");
  }
  if (const YAML::Node sigma = node["noise_sigma"]; sigma && sigma.IsScalar() && sigma.Scalar() == "auto")
    throw Error(ErrorKind::kConfig, joinPath(path, "noise_sigma"),
                "auto is the estimator's (node params, replay --noise-sigma=auto); here noise_sigma is "
                "the std of the simulated noise and needs a number");
  o.noise_sigma = readDouble(node, "noise_sigma", path, 0.0);
  o.validate();
  return o;
}

DesignOptions parseDesignOptions(const YAML::Node& plant_root, const Matrix& C) {
  DesignOptions options;
  options.lmi = parseLmiSection(plant_root);
  options.monte_carlo = parseMonteCarloSection(plant_root, C);
  options.monte_carlo.sampling = parseSamplingKeys(plant_root);  // absent: the exact path
  options.criterion = defaultCriterion(options.monte_carlo.sampling);
  return options;
}

}  // namespace reset_uio
