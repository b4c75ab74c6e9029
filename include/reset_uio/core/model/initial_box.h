#pragma once
// The known box of x(0) (Assumption 1): lower ≤ x(0) ≤ upper entrywise, lower_i = upper_i
// pinning x_i (a measured state). Its corners v_i start the vertex trajectories
// e_vi(0) = x̂(0) - v_i whose convex hull holds the true error (Theorem 3).
// One check for every user of the box (estimator options, gain design, vertex set):
// errors name `field`/lower or `field`/upper and count entries from 1, as yaml_fields does.
#include <string>
#include <vector>

#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

constexpr int kMaxFreeBoxAxes = 20;  // 2^20 corners at most: beyond, pin the measured states

struct InitialBox {
  Vector lower, upper;

  // n ≥ 1 entries each, finite, lower ≤ upper. Error(kSize / kNonFinite / kConfig) naming
  // field + "/lower" or field + "/upper". Any number of free axes (the uniform W₀ needs no corners).
  void validate(long n, const std::string& field = "initial_state_box") const;
  // 2^(number of axes with lower_i < upper_i), without building the corners. Validates
  // (n = lower.size()); more than kMaxFreeBoxAxes free axes is Error(kConfig, field).
  long vertexCount(const std::string& field = "initial_state_box") const;
  // The vertexCount() corners as columns (duplicates dropped where lower_i = upper_i).
  // Corner c takes upper on the a-th free axis where bit a of c is set, lower elsewhere.
  Matrix vertices(const std::string& field = "initial_state_box") const;
  // e_vi(0) = x̂(0) - v_i over the corners; Error(kSize, "x_hat0") unless n entries.
  Matrix vertexErrors(const Vector& x_hat0, const std::string& field = "initial_state_box") const;

 private:
  std::vector<long> freeAxes(const std::string& field) const;  // validated, at most the limit
};

// InitialBox{lower, upper}.vertexErrors(x_hat0), for callers holding the bounds apart.
Matrix initialVertexErrors(const Vector& x_hat0, const Vector& lower, const Vector& upper);

}  // namespace reset_uio
