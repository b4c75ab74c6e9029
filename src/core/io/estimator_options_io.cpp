#include "reset_uio/core/io/estimator_options_io.h"

#include <optional>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/io/yaml_fields.h"

namespace reset_uio {

namespace {
// reset_floor: auto (the default) or a number V >= 0 (checked by EstimatorOptions::validate).
// reset_floor_auto (optional, the node's dynamic_reconfigure switch, written back to the
// param server): true = auto whatever reset_floor says, false = the number reset_floor.
std::optional<double> readResetFloor(const YAML::Node& root, const std::string& path) {
  const YAML::Node field = root["reset_floor"];
  const bool given = field && !field.IsNull() && !(field.IsScalar() && field.Scalar() == "auto");
  if (readBool(root, "reset_floor_auto", path, !given)) return std::nullopt;  // auto
  if (!given)
    throw Error(ErrorKind::kConfig, joinPath(path, "reset_floor"), "a number is needed when reset_floor_auto is false");
  return readDouble(root, "reset_floor", path);
}

bool isAuto(const YAML::Node& field) { return field && field.IsScalar() && field.Scalar() == "auto"; }

// noise_sigma: a number, or auto (estimated online, noise_estimate.h). noise_sigma_auto
// (optional, the node's dynamic_reconfigure switch, written back to the param server):
// true = auto whatever noise_sigma says, false = the number noise_sigma.
void readNoiseSigma(const YAML::Node& root, const std::string& path, EstimatorOptions& options) {
  const bool written_auto = isAuto(root["noise_sigma"]);
  options.noise_sigma_auto = readBool(root, "noise_sigma_auto", path, written_auto);
  if (written_auto) {
    if (!options.noise_sigma_auto)
      throw Error(ErrorKind::kConfig, joinPath(path, "noise_sigma"),
                  "a number is needed when noise_sigma_auto is false");
    options.noise_sigma = 0.0;  // none declared: the estimate replaces it
  } else {
    options.noise_sigma = readDouble(root, "noise_sigma", path, options.noise_sigma);
  }
  options.noise_sigma_window = readDouble(root, "noise_sigma_window", path, options.noise_sigma_window);
}
}  // namespace

InitialEstimate readInitialEstimate(const YAML::Node& node, const std::string& key, const std::string& path,
                                    long n, Vector* x_hat0, InitialEstimate fallback) {
  const YAML::Node field = node[key];
  if (!field || field.IsNull()) return fallback;
  if (field.IsScalar()) {
    if (field.Scalar() == toString(InitialEstimate::kFromOutput)) return InitialEstimate::kFromOutput;
    throw Error(ErrorKind::kConfig, joinPath(path, key),
                "expected from_output or a list of " + std::to_string(n) + " numbers, got '" + field.Scalar() + "'");
  }
  *x_hat0 = readVector(node, key, path, n);
  return InitialEstimate::kGiven;
}

EstimatorOptions parseEstimatorOptions(const YAML::Node& root, int n, const std::string& path) {
  EstimatorOptions options;
  options.x_hat0 = Vector::Zero(n);
  options.x_hat0_mode = readInitialEstimate(root, "x_hat0", path, n, &options.x_hat0, InitialEstimate::kFromOutput);
  options.slab_k = readDouble(root, "slab_k", path, options.slab_k);
  const YAML::Node box = requireKey(root, "initial_state_box", path);
  options.box_lower = readVector(box, "lower", joinPath(path, "initial_state_box"), n);
  options.box_upper = readVector(box, "upper", joinPath(path, "initial_state_box"), n);
  // Every default is the one of EstimatorOptions / SupervisorOptions.
  SupervisorOptions& s = options.supervisor;
  s.law = resetLawFromInt(readInt(root, "reset_law", path, static_cast<int>(s.law)), joinPath(path, "reset_law"));
  s.epsilon = readDouble(root, "epsilon", path, s.epsilon);
  s.enable_reset = readBool(root, "enable_reset", path, s.enable_reset);
  s.rearm = readBool(root, "rearm_on_fresh_entry", path, s.rearm == TauRearm::kFreshEntry)
                ? TauRearm::kFreshEntry
                : TauRearm::kImmediate;
  options.max_gap = readDouble(root, "max_gap", path, options.max_gap);
  s.min_reset_interval = readDouble(root, "min_reset_interval", path, s.min_reset_interval);
  readNoiseSigma(root, path, options);
  options.reset_floor = readResetFloor(root, path);
  options.reset_floor_kappa = readDouble(root, "reset_floor_kappa", path, options.reset_floor_kappa);
  options.interval_noise_k = readDouble(root, "interval_noise_k", path, options.interval_noise_k);
  // max_abs_value: auto (the default, value_bound.h's rule) or a number > 0 (.inf = off)
  if (const YAML::Node field = root["max_abs_value"]; field && !field.IsNull() && !isAuto(field))
    options.max_abs_value = readDouble(root, "max_abs_value", path);
  options.validate(n);
  return options;
}

}  // namespace reset_uio
