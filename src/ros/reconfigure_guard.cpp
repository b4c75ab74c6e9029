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

// The whole request as one options change: validated whole (derived values included) before
// anything is committed (SampledEstimator::setOptions), so a refusal changes nothing.
void apply(const ResetUIOConfig& c, SampledEstimator& est) {
  EstimatorOptions next = est.options();
  next.supervisor.law = resetLawFromInt(c.reset_law, "reset_law");
  next.supervisor.epsilon = c.epsilon;
  next.supervisor.enable_reset = c.enable_reset;
  next.supervisor.rearm = c.rearm_on_fresh_entry ? TauRearm::kFreshEntry : TauRearm::kImmediate;
  next.supervisor.min_reset_interval = c.min_reset_interval;
  next.noise_sigma_auto = c.noise_sigma_auto;  // turned on: a fresh estimate
  next.noise_sigma = c.noise_sigma;
  next.reset_floor = c.reset_floor_auto ? std::nullopt : std::optional(c.reset_floor);
  next.reset_floor_kappa = c.reset_floor_kappa;
  est.setOptions(next);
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
  std::string blame;  // the derived value that failed, when no field of the request is to blame
  // One refused field per pass: the others are applied on the next.
  for (size_t pass = 0; pass <= std::size(kDoubleFields) + 1; ++pass) {
    try {
      apply(requested, est);
      return refused;
    } catch (const Error& err) {
      std::string field = err.field();
      if (const size_t slash = field.rfind('/'); slash != std::string::npos) field = field.substr(slash + 1);
      const std::string was = valueText(requested, field);
      // A derived value (the auto floor from noise_sigma and κ) names a field the request may
      // not have changed: putting it back would change nothing, the request is refused whole.
      if (was == valueText(effective, field) || !restoreField(requested, effective, field)) {
        blame = field + ": " + err.reason();
        break;
      }
      refused.push_back(field + " = " + was + " refused: " + err.reason() + "; keeps " +
                        valueText(effective, field));
    }
  }
  // Not one field to blame (or a combination): nothing of this request applies.
  refused.push_back("the request as a whole refused" + (blame.empty() ? std::string() : " (" + blame + ")") +
                    ": it keeps the effective config");
  requested = effective;  // in force still: a refused setOptions commits nothing
  return refused;
}

}  // namespace reset_uio::ros_io
