#include "reset_uio/core/io/diagnosis_options_io.h"

#include <cmath>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/io/yaml_fields.h"

namespace reset_uio {

ResidualDetectorOptions parseResidualDetectorOptions(const YAML::Node& root, const std::string& path) {
  ResidualDetectorOptions o;
  const YAML::Node field = root.IsMap() ? root["residual_threshold"] : YAML::Node();
  if (field && !field.IsNull() && !(field.IsScalar() && field.Scalar() == "auto"))
    o.threshold = readDouble(root, "residual_threshold", path);
  o.hold_time = readDouble(root, "residual_hold_time", path, o.hold_time);
  // 0 from the params is refused: the alarm would follow every sample, and with noise near the
  // threshold it toggles at the sample rate (250 times/s measured at 250 Hz); the class itself
  // keeps 0 (the unit tests' per-sample decisions).
  if (!(o.hold_time > 0.0) && std::isfinite(o.hold_time) && o.hold_time >= 0.0)
    throw Error(ErrorKind::kConfig, joinPath(path, "residual_hold_time"),
                "must be > 0 s: 0 lets the alarm rise and fall at every sample (with noise near the "
                "threshold, at the sample rate); give at least one sample period (default 0.1)");
  o.false_alarm_rate = readDouble(root, "residual_false_alarm_rate", path, o.false_alarm_rate);
  try {
    o.validate();
  } catch (const Error& err) {  // named as the caller's params are
    throw Error(err.kind(), joinPath(path, err.field()), err.reason());
  }
  return o;
}

DiagnosisOptions parseDiagnosisOptions(const YAML::Node& root, const std::string& path) {
  DiagnosisOptions options;
  options.detector = parseResidualDetectorOptions(root, path);
  if (!root) return options;
  options.unknown_input_filter = readDouble(root, "unknown_input_filter", path, options.unknown_input_filter);
  if (!std::isfinite(options.unknown_input_filter) || options.unknown_input_filter < 0.0)
    throw Error(ErrorKind::kConfig, joinPath(path, "unknown_input_filter"),
                "must be a finite number of seconds >= 0 (0 = no filter)");
  return options;
}

}  // namespace reset_uio
