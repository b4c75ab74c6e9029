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
  const int law = readInt(root, "reset_law", path, 1);
  if (law < 1 || law > 4)
    throw Error(ErrorKind::kConfig, path + "/reset_law", "must be 1, 2, 3 or 4, got " + std::to_string(law));
  options.supervisor.law = resetLawFromInt(law);
  options.supervisor.epsilon = readDouble(root, "epsilon", path, 0.005);
  options.supervisor.enable_reset = readBool(root, "enable_reset", path, true);
  options.supervisor.rearm = readBool(root, "rearm_on_fresh_entry", path, false)
                                 ? TauRearm::kFreshEntry
                                 : TauRearm::kImmediate;
  options.max_gap = readDouble(root, "max_gap", path, 1.0);
  options.validate(n);
  return options;
}

}  // namespace reset_uio
