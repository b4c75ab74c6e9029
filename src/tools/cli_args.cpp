#include "cli_args.h"

#include <cmath>
#include <sstream>

namespace reset_uio::tools {

CliArgs::CliArgs(const std::vector<std::string>& args, const std::set<std::string>& value_flags,
                 const std::set<std::string>& bool_flags) {
  for (size_t i = 0; i < args.size(); ++i) {
    std::string arg = args[i];
    if (arg == "-o") arg = "--output";
    if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
      positionals_.push_back(arg);
      continue;
    }
    std::string key = arg.substr(2), value;
    const auto eq = key.find('=');
    const bool inline_value = eq != std::string::npos;
    if (inline_value) {
      value = key.substr(eq + 1);
      key = key.substr(0, eq);
    }
    if (bool_flags.count(key)) {
      if (inline_value) throw UsageError("--" + key + " takes no value");
      bools_.insert(key);
    } else if (value_flags.count(key)) {
      if (!inline_value) {
        if (i + 1 >= args.size()) throw UsageError("--" + key + " needs a value");
        value = args[++i];
      }
      values_[key] = value;
    } else {
      throw UsageError("unknown option --" + key);
    }
  }
}

std::string CliArgs::positional(size_t i, const std::string& what) const {
  if (i >= positionals_.size()) throw UsageError("missing argument: " + what);
  return positionals_[i];
}

bool CliArgs::has(const std::string& flag) const {
  return bools_.count(flag) > 0 || values_.count(flag) > 0;
}

std::string CliArgs::get(const std::string& flag, const std::string& fallback) const {
  const auto it = values_.find(flag);
  return it == values_.end() ? fallback : it->second;
}

double CliArgs::getDouble(const std::string& flag, double fallback) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) return fallback;
  size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(it->second, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != it->second.size() || !std::isfinite(value))
    throw UsageError("--" + flag + " expects a finite number, got '" + it->second + "'");
  return value;
}

long CliArgs::getInt(const std::string& flag, long fallback) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) return fallback;
  size_t used = 0;
  long value = 0;
  try {
    value = std::stol(it->second, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != it->second.size())
    throw UsageError("--" + flag + " expects an integer, got '" + it->second + "'");
  return value;
}

long CliArgs::getInt(const std::string& flag, long fallback, long lo, long hi) const {
  const long value = getInt(flag, fallback);
  if (value < lo || value > hi)
    throw UsageError("--" + flag + " must be " +
                     (hi == std::numeric_limits<long>::max() ? ">= " + std::to_string(lo)
                                                             : "in " + std::to_string(lo) + ".." + std::to_string(hi)) +
                     ", got " + std::to_string(value));
  return value;
}

std::optional<Eigen::VectorXd> CliArgs::getVector(const std::string& flag) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) return std::nullopt;
  return parseVector(it->second, flag);
}

Eigen::VectorXd parseVector(const std::string& text, const std::string& flag) {
  std::vector<double> entries;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(value))
      throw UsageError("--" + flag + ": '" + item + "' is not a finite number (expected e.g. 1,2,3)");
    entries.push_back(value);
  }
  if (entries.empty()) throw UsageError("--" + flag + " is empty (expected e.g. 1,2,3)");
  return Eigen::Map<Eigen::VectorXd>(entries.data(), static_cast<long>(entries.size()));
}

}  // namespace reset_uio::tools
