#pragma once
// The plausibility bound on magnitudes, `max_abs_value` (the hardening against huge values): every entry of
// y, u, x̂(0) and the box must satisfy |v| ≤ M. Huge but finite numbers are no data: with
// |e| ≈ 1e160, V = eᵀPe overflows to Inf, and a y of 1e300 takes ln(1e300) ≈ 690 time
// constants of N to forget. The rule (doc/robustness.md):
//   given:  M = max_abs_value (∞ turns the bound off; the finiteness checks stay);
//   auto:   M = kAutoValueFactor · S, S = max(1, max_j |box_j|, max_i Σ_j |C_ij| b_j),
//           b_j = max(|lower_j|, |upper_j|): the largest |x_j| and |y_i| = |(C x)_i| the
//           box allows (interval arithmetic). A y or u may also reach kAutoValueFactor ×
//           the largest |entry| of the last accepted sample's y or u (outputs that grow),
//           never more than kMaxAutoValue, so |e| ≤ 2e100 keeps V finite.
// A box is refused under auto when kAutoValueFactor · S > kMaxAutoValue (give a number).
#include <optional>
#include <string>

#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

constexpr double kAutoValueFactor = 1e6;  // how far beyond the design's scale a value may lie
constexpr double kMaxAutoValue = 1e100;   // auto's ceiling: (2e100)² ‖P‖ is far from overflow

// S of the auto rule (above) for output matrix C and the box.
double designValueScale(const Matrix& C, const Vector& lower, const Vector& upper);

// M of the rule: the number given, or auto's kAutoValueFactor · S; under auto
// Error(kConfig, "initial_state_box") when that exceeds kMaxAutoValue.
double resolveMaxAbsValue(const std::optional<double>& given, const Matrix& C, const Vector& lower,
                          const Vector& upper);

// The bound for a run-time y or u: M, or under auto max(M, kAutoValueFactor · max|last|)
// capped at kMaxAutoValue (last empty: M).
double runTimeBound(double M, bool automatic, const Vector& last);

// Index of the first entry with |v_i| > bound, or -1.
long firstBeyond(const Vector& v, double bound);

// Error(kConfig, field) "entry i = v exceeds max_abs_value = M" if an entry is beyond M
// (entries counted from 1, as yaml_fields does).
void requireWithinBound(const Vector& v, double M, const std::string& field);

}  // namespace reset_uio
