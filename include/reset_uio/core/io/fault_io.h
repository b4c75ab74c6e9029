#pragma once
// The faults of a simulated plant read from YAML (fault_injection.h has the YAML form): the
// keys actuator_fault and sensor_fault, as plant_sim_node takes them as private params.
#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "reset_uio/core/simulation/fault_injection.h"

namespace reset_uio {

// One file's key table for both: entry, type, value, start, end.
// Error(kConfig/kNonFinite) naming path/key: not a map, unknown key, unknown type (ramp is
// the actuator's word, drift the sensor's), entry not an integer in [0, size), value missing
// (or given for stuck), start not finite ≥ 0, end not > start. A null or absent node: none.
std::optional<FaultSpec> parseActuatorFault(const YAML::Node& node, const std::string& path, int q);
std::optional<FaultSpec> parseSensorFault(const YAML::Node& node, const std::string& path, int p);

// The keys actuator_fault and sensor_fault of `params` (at `path`, "~" for a node's
// private params): errors name e.g. "~sensor_fault/type".
FaultInjector parseFaultInjector(const YAML::Node& params, const std::string& path, int q, int p);

}  // namespace reset_uio
