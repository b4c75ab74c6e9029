#include "reset_uio/core/estimator_options_io.h"

#include "reset_uio/core/errors.h"
#include "reset_uio/core/yaml_fields.h"

namespace reset_uio {

EstimatorOptions parseEstimatorOptions(const YAML::Node& root, int n, const std::string& path) {
  EstimatorOptions options;
  options.x_hat0 = root["x_hat0"] ? readVector(root, "x_hat0", path, n) : Vector::Zero(n);
  const YAML::Node box = requireKey(root, "initial_state_box", path);
  options.box_lower = readVector(box, "lower", path + "/initial_state_box", n);
  options.box_upper = readVector(box, "upper", path + "/initial_state_box", n);
  // Every default is the one of EstimatorOptions / SupervisorOptions.
  SupervisorOptions& s = options.supervisor;
  s.law = resetLawFromInt(readInt(root, "reset_law", path, static_cast<int>(s.law)), path + "/reset_law");
  s.epsilon = readDouble(root, "epsilon", path, s.epsilon);
  s.enable_reset = readBool(root, "enable_reset", path, s.enable_reset);
  s.rearm = readBool(root, "rearm_on_fresh_entry", path, s.rearm == TauRearm::kFreshEntry)
                ? TauRearm::kFreshEntry
                : TauRearm::kImmediate;
  options.max_gap = readDouble(root, "max_gap", path, options.max_gap);
  options.validate(n);
  return options;
}

}  // namespace reset_uio
