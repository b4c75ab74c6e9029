#include "reset_uio/core/simulation/fault_injection.h"

#include <cmath>
#include <utility>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

double FaultSpec::offsetAt(double t) const {
  if (!activeAt(t)) return 0.0;
  switch (type) {
    case FaultType::kBias: return value;
    case FaultType::kRamp: return value * (t - start);
    case FaultType::kStuck: return 0.0;
  }
  return 0.0;
}

FaultInjector::FaultInjector(std::optional<FaultSpec> actuator, std::optional<FaultSpec> sensor)
    : actuator_(std::move(actuator)), sensor_(std::move(sensor)) {}

Vector FaultInjector::actuatorInput(double t, const Vector& u) const {
  Vector out = u;
  if (actuator_ && actuator_->entry < out.size()) out(actuator_->entry) += actuator_->offsetAt(t);
  return out;
}

Vector FaultInjector::sensorOutput(double t, const Vector& y) {
  Vector out = y;
  if (!sensor_ || sensor_->entry >= out.size()) return out;
  const int j = sensor_->entry;
  if (sensor_->type != FaultType::kStuck) {
    out(j) += sensor_->offsetAt(t);
  } else if (sensor_->activeAt(t)) {
    if (!stuck_value_) stuck_value_ = y(j);  // the reading at the first sample t ≥ t_f
    out(j) = *stuck_value_;
  } else {
    stuck_value_.reset();  // released at t_end
  }
  return out;
}

bool FaultInjector::activeAt(double t) const {
  return (actuator_ && actuator_->activeAt(t)) || (sensor_ && sensor_->activeAt(t));
}

}  // namespace reset_uio
