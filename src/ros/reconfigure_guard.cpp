#include "reset_uio/ros/reconfigure_guard.h"

#include <cmath>
#include <iterator>
#include <sstream>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/model/reset_law.h"

namespace reset_uio::ros_io {

namespace {

// The numeric fields by the names the core's Errors use; bools cannot be out of range.
struct NumericField {
  const char* name;
  double ResetUIOConfig::*value;
};
constexpr NumericField kDoubleFields[] = {
    {"epsilon", &ResetUIOConfig::epsilon},
    {"noise_sigma", &ResetUIOConfig::noise_sigma},
    {"reset_floor", &ResetUIOConfig::reset_floor},
    {"reset_floor_kappa", &ResetUIOConfig::reset_floor_kappa},
    {"min_reset_interval", &ResetUIOConfig::min_reset_interval},
};

std::string valueText(const ResetUIOConfig& c, const std::string& field) {
  std::ostringstream out;  // 6 significant digits: 0.9995, 1e-07, nan, inf
  if (field == "reset_law") out << c.reset_law;
  for (const NumericField& f : kDoubleFields)
    if (field == f.name) out << c.*f.value;
  return out.str();
}

// Puts back the effective value of `field`; false if it names no reconfigurable field.
bool restoreField(ResetUIOConfig& c, const ResetUIOConfig& effective, const std::string& field) {
  if (field == "reset_law") {
    c.reset_law = effective.reset_law;
    return true;
  }
  for (const NumericField& f : kDoubleFields)
    if (field == f.name) {
      c.*f.value = effective.*f.value;
      return true;
    }
  return false;
}

void apply(const ResetUIOConfig& c, SampledEstimator& est) {
  SupervisorOptions options = est.options().supervisor;
  options.law = resetLawFromInt(c.reset_law, "reset_law");
  options.epsilon = c.epsilon;
  options.enable_reset = c.enable_reset;
  options.rearm = c.rearm_on_fresh_entry ? TauRearm::kFreshEntry : TauRearm::kImmediate;
  options.min_reset_interval = c.min_reset_interval;
  est.setSupervisorOptions(options);
  if (c.noise_sigma_auto != est.options().noise_sigma_auto)
    est.setNoiseSigmaAuto(c.noise_sigma_auto);  // on: a fresh estimate
  est.setNoiseOptions(c.noise_sigma, c.reset_floor_auto ? std::nullopt : std::optional(c.reset_floor),
                      c.reset_floor_kappa);
}

}  // namespace

ResetUIOConfig effectiveConfig(const SampledEstimator& est, bool publish_baseline) {
  const EstimatorOptions& o = est.options();
  ResetUIOConfig c = ResetUIOConfig::__getDefault__();
  c.reset_law = static_cast<int>(o.supervisor.law);
  c.epsilon = o.supervisor.epsilon;
  c.enable_reset = o.supervisor.enable_reset;
  c.rearm_on_fresh_entry = o.supervisor.rearm == TauRearm::kFreshEntry;
  c.min_reset_interval = o.supervisor.min_reset_interval;
  c.noise_sigma = o.noise_sigma;
  c.noise_sigma_auto = o.noise_sigma_auto;
  c.reset_floor_auto = !o.reset_floor.has_value();
  c.reset_floor = o.reset_floor.value_or(0.0);
  c.reset_floor_kappa = o.reset_floor_kappa;
  c.publish_baseline = publish_baseline;
  return c;
}

std::vector<std::string> applyReconfigure(ResetUIOConfig& requested, SampledEstimator& est) {
  const ResetUIOConfig effective = effectiveConfig(est, requested.publish_baseline);
  std::vector<std::string> refused;
  // A non-finite number is refused even where the core would not look at it now (reset_floor
  // while reset_floor_auto is on): the server must never report NaN or Inf.
  for (const NumericField& f : kDoubleFields)
    if (!std::isfinite(requested.*f.value)) {
      refused.push_back(std::string(f.name) + " = " + valueText(requested, f.name) +
                        " refused: must be a finite number; keeps " + valueText(effective, f.name));
      requested.*f.value = effective.*f.value;
    }
  // One refused field per pass: the others are applied on the next.
  for (size_t pass = 0; pass <= std::size(kDoubleFields) + 1; ++pass) {
    try {
      apply(requested, est);
      return refused;
    } catch (const Error& err) {
      std::string field = err.field();
      if (const size_t slash = field.rfind('/'); slash != std::string::npos) field = field.substr(slash + 1);
      const std::string was = valueText(requested, field);
      if (!restoreField(requested, effective, field)) break;
      refused.push_back(field + " = " + was + " refused: " + err.reason() + "; keeps " +
                        valueText(effective, field));
    }
  }
  // Not one field to blame (or a combination): nothing of this request applies.
  refused.push_back("the request as a whole refused: it keeps the effective config");
  requested = effective;
  try {
    apply(requested, est);
  } catch (const Error&) {  // the effective config was applied once: it cannot fail
  }
  return refused;
}

}  // namespace reset_uio::ros_io
