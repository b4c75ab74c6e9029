#pragma once
// What the residual r = y - C x̂ of the C-UIO (uio_design.h) can see of an additive fault
// (the fault alarm's reach; Chen & Patton ch. 3). With e = x̂ - x and ε = Z - M x:
//   actuator fault f on u_j, x' = A x + B (u + e_j f) + D v:
//     ε' = N ε - M B_j f  (LC - MA = -NM, MD = 0),  e = ε,  r = -C ε
//     r(s) = C (sI - N)⁻¹ M B_j f(s),            DC gain  -C N⁻¹ M B_j;
//   sensor fault f on y_j, y = C x + e_j f:
//     ε' = N ε + L e_j f,  e = ε - E e_j f,  r = (I + C E) e_j f - C ε
//     r(s) = [(I + C E) - C (sI - N)⁻¹ L] e_j f(s),  DC gain (I + C E + C N⁻¹ L) e_j.
// A direction is detectable when its transfer function is not identically zero: the direct
// term or one of the Markov parameters C N^k b, k = 0..n-1 (Cayley-Hamilton), is nonzero.
// A detectable direction with zero DC gain shows a constant fault only while N's transient
// lasts ("transient only"); a nonzero DC gain leaves a persistent r ("persistent").
// Zero is relative: |value| ≤ kFaultGainTolerance times the norms it is made of.
// The C-UIO's residual; the R-UIO's jumps (e⁺ = H e) change the transient, not which
// directions the flow is decoupled from. A constant fault keeps y constant at steady
// state, so the sampled path (y linear between samples) has the same DC gains.
#include <string>
#include <vector>

#include "reset_uio/core/observer/observer_config.h"

namespace reset_uio {

constexpr double kFaultGainTolerance = 1e-9;  // relative: below it a gain counts as zero

enum class FaultKind { kActuator, kSensor };
enum class FaultVisibility { kPersistent, kTransientOnly, kNotDetectable };
const char* toString(FaultVisibility visibility);  // "persistent", "transient only", "not detectable"

struct FaultDirection {
  FaultKind kind = FaultKind::kActuator;
  int index = 0;             // entry of u (actuator) or y (sensor), 0-based
  std::string name;          // "u_1", "y_2" (1-based, the CSV convention)
  Vector dc_gain;            // r at steady state per unit constant fault (p entries)
  double dc_gain_norm = 0.0; // ‖dc_gain‖₂
  double dc_relative = 0.0;  // ‖dc_gain‖ over its scale (≤ kFaultGainTolerance: zero)
  double markov_relative = 0.0;  // largest of the direct term and C N^k b over their scales
  FaultVisibility visibility = FaultVisibility::kNotDetectable;
};

// Every actuator direction u_1..u_q, then every sensor direction y_1..y_p. Validates the
// config (Error naming the matrix; N Hurwitz, so N⁻¹ exists).
std::vector<FaultDirection> faultSensitivity(const ObserverConfig& config);

}  // namespace reset_uio
