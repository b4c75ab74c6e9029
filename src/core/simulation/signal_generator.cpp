#include "reset_uio/core/simulation/signal_generator.h"

#include <cmath>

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

SignalGenerator SignalGenerator::zero(int size) {
  SignalGenerator signal;
  signal.a_ = Vector::Zero(size);
  return signal;
}

SignalGenerator SignalGenerator::fromYaml(const YAML::Node& node, const std::string& path,
                                          int size) {
  if (!node || node.IsNull()) return zero(size);
  if (!node.IsMap()) throw Error(ErrorKind::kConfig, path, "expected a map with a 'type' key");
  SignalGenerator s;
  s.type_ = parseType(readString(node, "type", path, "constant"), path);
  switch (s.type_) {
    case Type::kConstant:
      s.a_ = readEntries(node, "value", path, size, 0.0);
      break;
    case Type::kStep:
      s.a_ = readEntries(node, "initial", path, size, 0.0);
      s.b_ = readEntries(node, "final", path, size, 1.0);
      s.time_ = readDouble(node, "time", path, 1.0);
      break;
    case Type::kSine:
    case Type::kSquare:
      s.a_ = readEntries(node, "amplitude", path, size, 1.0);
      s.b_ = readEntries(node, "frequency", path, size, 1.0);
      s.c_ = readEntries(node, "phase", path, size, 0.0);
      s.d_ = readEntries(node, "offset", path, size, 0.0);
      break;
    case Type::kRandomWalk:
      s.a_ = readEntries(node, "sigma", path, size, 1.0);
      s.walk_ = readEntries(node, "initial", path, size, 0.0);
      s.rng_.seed(static_cast<unsigned long>(readInt(node, "seed", path, 1)));
      break;
  }
  return s;
}

Vector SignalGenerator::at(double t) {
  switch (type_) {
    case Type::kConstant: return a_;
    case Type::kStep: return t < time_ ? a_ : b_;
    case Type::kSine:
      return d_ + a_.cwiseProduct(
                      (2.0 * M_PI * b_ * t + c_).unaryExpr([](double x) { return std::sin(x); }));
    case Type::kSquare: {
      Vector w = d_;
      for (int i = 0; i < w.size(); ++i) {
        const double cycles = b_(i) * t + c_(i) / (2.0 * M_PI);  // periods of the sine since its zero
        w(i) += cycles - std::floor(cycles) < 0.5 ? a_(i) : -a_(i);
      }
      return w;
    }
    case Type::kRandomWalk: {
      const double dt = t - t_last_;
      if (dt > 0.0) {
        std::normal_distribution<double> normal;
        for (int i = 0; i < walk_.size(); ++i) walk_(i) += a_(i) * std::sqrt(dt) * normal(rng_);
        t_last_ = t;
      }
      return walk_;
    }
  }
  return a_;
}

}  // namespace reset_uio
