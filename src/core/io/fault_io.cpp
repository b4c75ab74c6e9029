#include "reset_uio/core/io/fault_io.h"

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/io/yaml_fields.h"

namespace reset_uio {

namespace {

const KnownKeys kFaultKeys = {"entry", "type", "value", "start", "end"};

struct TypeName {
  const char* name;
  FaultType type;
};

// `names` are the words this side accepts (ramp for u, drift for y: the same f).
std::optional<FaultSpec> parseFault(const YAML::Node& node, const std::string& path, int size,
                                    std::initializer_list<TypeName> names, const char* what) {
  if (!node || node.IsNull()) return std::nullopt;
  if (!node.IsMap()) throw Error(ErrorKind::kConfig, path, "expected a map with a 'type' key");
  rejectUnknownKeys(node, path, kFaultKeys);  // the fault's own map: a typo is no silent 0
  FaultSpec f;
  const YAML::Node type_node = requireKey(node, "type", path);
  if (!type_node.IsScalar()) throw Error(ErrorKind::kConfig, joinPath(path, "type"), "expected a string");
  const std::string type = type_node.Scalar();
  std::string known;
  bool found = false;
  for (const TypeName& n : names) {
    known += (known.empty() ? "" : ", ") + std::string(n.name);
    if (type == n.name) f.type = n.type, found = true;
  }
  if (!found)
    throw Error(ErrorKind::kConfig, joinPath(path, "type"), "'" + type + "' is not one of " + known);
  const int entry = readInt(node, "entry", path, 0);
  if (entry < 0 || entry >= size)
    throw Error(ErrorKind::kConfig, joinPath(path, "entry"),
                std::to_string(entry) + " is not an entry of " + what + " (0-based, " +
                    std::to_string(size) + " entries)");
  f.entry = entry;
  if (f.type == FaultType::kStuck) {
    if (node["value"])
      throw Error(ErrorKind::kConfig, joinPath(path, "value"), "stuck takes no value (y_j freezes)");
  } else {
    f.value = readDouble(node, "value", path);  // required: an absent value is no fault
  }
  f.start = readDouble(node, "start", path, 0.0);
  if (f.start < 0.0) throw Error(ErrorKind::kConfig, joinPath(path, "start"), "must be ≥ 0 s");
  f.end = readDouble(node, "end", path, f.end);
  if (!(f.end > f.start)) throw Error(ErrorKind::kConfig, joinPath(path, "end"), "must be > start");
  return f;
}

}  // namespace

std::optional<FaultSpec> parseActuatorFault(const YAML::Node& node, const std::string& path, int q) {
  return parseFault(node, path, q, {{"bias", FaultType::kBias}, {"ramp", FaultType::kRamp}}, "u");
}

std::optional<FaultSpec> parseSensorFault(const YAML::Node& node, const std::string& path, int p) {
  return parseFault(node, path, p,
                    {{"bias", FaultType::kBias}, {"drift", FaultType::kRamp}, {"stuck", FaultType::kStuck}},
                    "y");
}

FaultInjector parseFaultInjector(const YAML::Node& params, const std::string& path, int q, int p) {
  const auto child = [&](const char* key) { return params.IsMap() ? params[key] : YAML::Node(); };
  return FaultInjector(parseActuatorFault(child("actuator_fault"), joinPath(path, "actuator_fault"), q),
                       parseSensorFault(child("sensor_fault"), joinPath(path, "sensor_fault"), p));
}

}  // namespace reset_uio
