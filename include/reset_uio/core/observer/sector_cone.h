#pragma once
// Triangle meshes of the jump set J = {e | eᵀ F e ≤ 0} of (R-Obs) and its boundary, the
// quadric cone eᵀ F e = 0, in 2 or 3 chosen error coordinates (for rviz; ROS-free).
//
// The picture is the principal restriction F_I = F(I, I) to the coordinates I: the cone
// cut by the subspace where the other error coordinates are zero (exact when |I| = n).
//   3-D: F₃ = V Λ Vᵀ, z = Vᵀ e, the cone is Σ_k λ_k z_k² = 0. With λ_o the eigenvalue of
//        the odd sign and λ_a, λ_b the others, z_o = t, z_a = t √(|λ_o|/|λ_a|) cos θ,
//        z_b = t √(|λ_o|/|λ_b|) sin θ lies on it for every t, θ (a ruled surface); both
//        nappes t ≥ 0 and t ≤ 0 are drawn as fans from the apex 0 to a rim on the sphere
//        ‖e‖ = radius. Degenerate F₃ (a zero eigenvalue) gives planes, drawn as discs;
//        a definite F₃ gives the point 0 only (empty mesh).
//   2-D: the sector {eᵀ F₂ e ≤ 0} of the disc ‖e‖ ≤ radius as a filled fan from 0: in
//        eigen coordinates λ₁ z₁² + λ₂ z₂² ≤ 0; for λ₁ < 0 < λ₂ the two opposite sectors
//        |angle from ±v₁| ≤ atan √(-λ₁/λ₂), all of the disc if F₂ ≤ 0, nothing if F₂ > 0
//        (or if the set is the line z₁ = 0 of area zero).
// A mesh is a 3×(3T) matrix: T triangles as consecutive vertex triples (2-D meshes have
// z = 0), the layout of visualization_msgs/Marker TRIANGLE_LIST.
#include <vector>

#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

// F(I, I) for 0-based indices I into the n×n symmetric F. Throws Error(kSize) if an
// index is out of range.
Matrix principalRestriction(const Matrix& F, const std::vector<int>& indices);

// The cone eᵀ F₃ e = 0 (F₃ 3×3 symmetric) clipped to ‖e‖ ≤ radius; `segments` ≥ 3 rim
// points per nappe or disc. Relative eigenvalue tolerance `zero_tol` decides "λ = 0".
Matrix jumpConeMesh(const Matrix& F3, double radius, int segments = 64, double zero_tol = 1e-9);

// The sector {eᵀ F₂ e ≤ 0} (F₂ 2×2 symmetric) of the disc ‖e‖ ≤ radius as a fan of at
// least `segments` triangles over the full circle (fewer when only part is covered).
Matrix jumpSectorFan(const Matrix& F2, double radius, int segments = 64, double zero_tol = 1e-9);

}  // namespace reset_uio
