#pragma once
// The start of the observer: x̂(0) and the vertex set v_i of Theorem 3 (e_vi(0) = x̂(0) - v_i,
// the true error stays in their hull while x(0) ∈ conv{v_i}). Two ways:
//   given        x̂(0) as configured (the paper: 0) and the v_i = the corners of the box of x(0)
//   from_output  x̂(0) consistent with the first measurement y(0):
//                  x̂(0) = c + C⁺ (y(0) - C c),   c = the box centre, C⁺ the pseudo-inverse
//                (the least-norm move of c onto the measurement: y(0) in the measured directions,
//                the centre in the others), and the v_i = the vertices of the box cut by the
//                measurement slab
//                  P = {x : lower ≤ x ≤ upper, |C_j x - y_j(0)| ≤ δ_j},  δ_j = slab_k σ
//                (σ = 0: C x = y(0), the box's face through y(0)). P holds x(0) whenever the
//                box does and |noise_j| ≤ δ_j, so the vertices cover exactly what is unknown.
// The vertices are enumerated exactly: every choice of n linearly independent constraints
// among the box faces and slab faces, equalities (pinned box axes lower_i = upper_i, outputs
// with δ_j = 0) always active, is solved and kept if it satisfies all constraints; duplicates
// (degenerate vertices) are merged with a tolerance. The work is capped (kMaxActiveSets).
// Never throws on y(0): an empty P (y(0) inconsistent with the box beyond δ) falls back to
// the box corners, and an x̂(0) outside the box is moved into it, each with a note saying why.
#include <string>
#include <utility>
#include <vector>

#include "reset_uio/core/model/initial_box.h"

namespace reset_uio {

// δ = k σ per output: Gaussian noise stays within 3σ with probability 99.7 % per output.
constexpr double kDefaultSlabK = 3.0;
// Active sets (choices of constraints) the enumeration may try: ~1 s at n = 10.
constexpr double kMaxActiveSets = 4194304.0;  // 2^22

enum class InitialEstimate { kGiven, kFromOutput };
const char* toString(InitialEstimate mode);  // "given", "from_output"

struct InitialVertexSet {
  Vector x_hat0;                             // x̂(0)
  Matrix vertices;                           // the v_i as columns (n × N_v)
  std::vector<std::pair<long, long>> edges;  // vertex pairs joined by an edge of the polytope
  bool fallback = false;  // from_output found P empty: the v_i are the box corners
  bool moved = false;     // from_output moved c + C⁺(y(0) - C c) into the box / onto P
  std::string note;       // why (fallback, moved); empty otherwise
  Matrix vertexErrors() const { return (-vertices).colwise() + x_hat0; }  // e_vi(0) = x̂(0) - v_i
};

// given: the box corners (InitialBox::vertices order), edges between corners one free axis
// apart; Error(kSize, "x_hat0") unless n entries (the box's errors name `field`).
InitialVertexSet initialFromEstimate(const Vector& x_hat0, const InitialBox& box,
                                     const std::string& field = "initial_state_box");

// The number of active sets the enumeration of P tries for this C, box and δ (it does not
// depend on y(0)); validates C (n columns, finite), δ (p entries, finite, ≥ 0) and the box.
// Error(kConfig, "x_hat0") when it exceeds kMaxActiveSets, naming the limit.
double outputActiveSets(const Matrix& C, const InitialBox& box, const Vector& delta);

// from_output, as above: outputActiveSets() first (its errors), then Error(kSize /
// kNonFinite, "y0") for a bad y(0); nothing else throws.
InitialVertexSet initialFromOutput(const Matrix& C, const InitialBox& box, const Vector& y0,
                                   const Vector& delta);

// from_output while σ is unknown (noise_sigma: auto before σ̂ is valid): δ = ∞, the slab cuts
// nothing, so the v_i are the box corners (x(0) ∈ their hull whatever the noise) and x̂(0) =
// c + C⁺ (y(0) - C c) clipped into the box; always a note. Errors as initialFromOutput (y0, C, box).
InitialVertexSet initialFromOutputUnknownNoise(const Matrix& C, const InitialBox& box, const Vector& y0);

// Either of the two by `mode`; δ_j = slab_k σ on every output (σ the noise std on each y).
InitialVertexSet initialVertexSet(InitialEstimate mode, const Vector& x_hat0, const InitialBox& box,
                                  const Matrix& C, const Vector& y0, double slab_k, double sigma);

// slab_k must be finite and ≥ 0 (0 trusts y(0) exactly): Error(kConfig, "slab_k").
void validateSlabK(double slab_k);

}  // namespace reset_uio
