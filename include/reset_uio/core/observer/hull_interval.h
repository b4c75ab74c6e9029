#pragma once
// Certified interval estimate from the vertex hull (Theorem 3).
// With the model exact and x(0) in the box, the error e = x̂ - x stays in conv{e_vi(t)}:
// flows (e' = N e) and jumps (e⁺ = H e) are the same linear map for the true error and
// every vertex. Hence x(t) ∈ x̂(t) - conv{e_vi(t)} and, per state j,
//   x_j ∈ [x̂_j - max_i e_vi,j , x̂_j - min_i e_vi,j].
// The R-UIO's interval uses the supervisor's (jumping) vertices; the C-UIO's, the same
// initial vertices flowed without jumps, e_vi(t) = e^{N t} e_vi(0).
// Exact on the exact (continuous) path only: sampling (u held, y linear between samples)
// and noise on y are not in the hull.
#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

struct StateInterval {
  Vector lower, upper;  // x_lower ≤ x ≤ x_upper entry-wise
  Vector width() const { return upper - lower; }
};

// x̂ and the vertex errors e_vi as the columns of an n×N_v matrix (N_v ≥ 1).
// Error(kSize, "vertex_errors") when the sizes disagree or there is no vertex.
StateInterval hullInterval(const Vector& x_hat, const Matrix& vertex_errors);

}  // namespace reset_uio
