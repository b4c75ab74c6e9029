#pragma once
// Faults injected into a simulated plant (general-sys), for testing residual detection
// (residual_detector.h). t is in seconds since the simulation's start; a fault acts on
// t_f ≤ t < t_end (t_end absent: for ever).
//   actuator (one entry j of u, additive, on the plant's input only: the u the observer is
//   given stays the commanded one, so the observer does not know f):
//     u_plant = u + f(t) e_j,  bias: f = b,  ramp: f = slope · (t - t_f)
//   sensor (one entry j of y, on the measured y):
//     bias:  y_j + b     drift: y_j + slope · (t - t_f)
//     stuck: y_j frozen at its value at the first sample t ≥ t_f (noise included: a sensor
//            that stopped updating repeats its last reading)
// Sampled (plant_sim_node): f is evaluated at t_k and held over [t_k, t_{k+1}] like u_k.
// YAML form (type and value required, stuck takes no value; entry 0-based, 0 = u_1 / y_1,
// default 0; start default 0; end default none):
//   actuator_fault: {entry: 0, type: bias|ramp, value: 1.0, start: 20, end: 40}
//   sensor_fault:   {entry: 0, type: bias|drift|stuck, value: 0.5, start: 20}
// value is b or the slope (units of the entry, per second for ramp/drift).
#include <yaml-cpp/yaml.h>

#include <limits>
#include <optional>
#include <string>

#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

enum class FaultType { kBias, kRamp, kStuck };  // kRamp is the sensor's "drift"

struct FaultSpec {
  int entry = 0;                  // 0-based index into u (actuator) or y (sensor)
  FaultType type = FaultType::kBias;
  double value = 0.0;             // b, or the slope per second (ramp/drift); stuck: unused
  double start = 0.0;             // t_f (s)
  double end = std::numeric_limits<double>::infinity();  // t_end (s), > t_f
  bool activeAt(double t) const { return t >= start && t < end; }
  double offsetAt(double t) const;  // f(t) of bias/ramp while active, else 0 (stuck: 0)
};

// From YAML: parseActuatorFault, parseSensorFault, parseFaultInjector (io/fault_io.h).

// Both faults of a simulation; stateful (stuck remembers its value), so one per run.
class FaultInjector {
 public:
  FaultInjector() = default;
  FaultInjector(std::optional<FaultSpec> actuator, std::optional<FaultSpec> sensor);

  // u + f(t) e_j: what the plant receives (u unchanged without an actuator fault).
  Vector actuatorInput(double t, const Vector& u) const;
  // y with the sensor fault at t: what is measured. Call once per sample, t non-decreasing
  // (stuck captures y_j at the first call with t ≥ t_f).
  Vector sensorOutput(double t, const Vector& y);
  bool activeAt(double t) const;  // either fault active at t (the truth a test compares with)

  const std::optional<FaultSpec>& actuator() const { return actuator_; }
  const std::optional<FaultSpec>& sensor() const { return sensor_; }

 private:
  std::optional<FaultSpec> actuator_, sensor_;
  std::optional<double> stuck_value_;  // y_j at the first sample of a stuck fault
};

}  // namespace reset_uio
