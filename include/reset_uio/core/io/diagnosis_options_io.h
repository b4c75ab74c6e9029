#pragma once
// The fault-diagnosis options read from YAML: the same keys the ROS node takes as private
// params and `ruio_design replay --params` reads (residual_detector.h, diagnosis_outputs.h):
//   residual_threshold: auto | τ ≥ 0     residual_hold_time: 0.1 (s, > 0)
//   residual_false_alarm_rate: α ∈ (0, 0.5]     unknown_input_filter: 0 (s, ≥ 0; 0 = off)
#include <string>

#include <yaml-cpp/yaml.h>

#include "reset_uio/core/diagnosis/diagnosis_outputs.h"
#include "reset_uio/core/diagnosis/residual_detector.h"

namespace reset_uio {

// The keys residual_threshold (auto | τ ≥ 0; default auto), residual_hold_time and
// residual_false_alarm_rate of `root` (path "~" for private params); validated.
ResidualDetectorOptions parseResidualDetectorOptions(const YAML::Node& root, const std::string& path);

// The keys unknown_input_filter, residual_threshold, residual_hold_time and
// residual_false_alarm_rate of `root` (path "~" for private params); Error naming the key.
DiagnosisOptions parseDiagnosisOptions(const YAML::Node& root, const std::string& path);

}  // namespace reset_uio
