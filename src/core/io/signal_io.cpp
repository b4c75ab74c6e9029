#include "reset_uio/core/io/signal_io.h"

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/io/yaml_fields.h"

namespace reset_uio {

namespace {

// A vector of `size` entries, or one scalar used for every entry; fallback when absent.
Vector readEntries(const YAML::Node& node, const std::string& key, const std::string& path,
                   int size, double fallback) {
  const YAML::Node field = node[key];
  if (!field) return Vector::Constant(size, fallback);
  if (field.IsScalar()) return Vector::Constant(size, readDouble(node, key, path));
  return readVector(node, key, path, size);
}

SignalGenerator::Type parseType(const std::string& name, const std::string& path) {
  if (name == "constant") return SignalGenerator::Type::kConstant;
  if (name == "step") return SignalGenerator::Type::kStep;
  if (name == "sine") return SignalGenerator::Type::kSine;
  if (name == "square") return SignalGenerator::Type::kSquare;
  if (name == "random_walk") return SignalGenerator::Type::kRandomWalk;
  throw Error(ErrorKind::kConfig, path + "/type",
              "'" + name + "' is not one of constant, step, sine, square, random_walk");
}

}  // namespace

SignalGenerator parseSignalGenerator(const YAML::Node& node, const std::string& path, int size) {
  if (!node || node.IsNull()) return SignalGenerator::zero(size);
  if (!node.IsMap()) throw Error(ErrorKind::kConfig, path, "expected a map with a 'type' key");
  // the keys read in the order of the type's parameters: the first bad one is the one named
  const SignalGenerator::Type type = parseType(readString(node, "type", path, "constant"), path);
  switch (type) {
    case SignalGenerator::Type::kConstant:
      return SignalGenerator::constant(readEntries(node, "value", path, size, 0.0));
    case SignalGenerator::Type::kStep: {
      const Vector initial = readEntries(node, "initial", path, size, 0.0);
      const Vector final_value = readEntries(node, "final", path, size, 1.0);
      return SignalGenerator::step(initial, final_value, readDouble(node, "time", path, 1.0));
    }
    case SignalGenerator::Type::kSine:
    case SignalGenerator::Type::kSquare: {
      const Vector amplitude = readEntries(node, "amplitude", path, size, 1.0);
      const Vector frequency = readEntries(node, "frequency", path, size, 1.0);
      const Vector phase = readEntries(node, "phase", path, size, 0.0);
      const Vector offset = readEntries(node, "offset", path, size, 0.0);
      return type == SignalGenerator::Type::kSine ? SignalGenerator::sine(amplitude, frequency, phase, offset)
                  : SignalGenerator::square(amplitude, frequency, phase, offset);
    }
    case SignalGenerator::Type::kRandomWalk: {
      const Vector sigma = readEntries(node, "sigma", path, size, 1.0);
      const Vector initial = readEntries(node, "initial", path, size, 0.0);
      return SignalGenerator::randomWalk(sigma, initial, readInt(node, "seed", path, 1));
    }
  }
  return SignalGenerator::zero(size);
}

}  // namespace reset_uio
