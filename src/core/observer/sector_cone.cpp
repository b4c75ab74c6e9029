#include "reset_uio/core/observer/sector_cone.h"

#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

namespace {
constexpr double kPi = 3.14159265358979323846;

void requireMeshArgs(const Matrix& F, long size, double radius, int segments, const char* name) {
  requireShape(F, size, size, name);
  requireFinite(F, name);
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw Error(ErrorKind::kInput, "radius", "must be finite and > 0");
  if (segments < 3) throw Error(ErrorKind::kInput, "segments", "must be >= 3");
}

// Appends the triangle (0, a, b): every mesh here is a fan from the apex e = 0.
void addApexTriangle(std::vector<Eigen::Vector3d>& out, const Eigen::Vector3d& a,
                     const Eigen::Vector3d& b) {
  out.push_back(Eigen::Vector3d::Zero());
  out.push_back(a);
  out.push_back(b);
}

// Disc ‖e‖ ≤ radius of the plane spanned by the orthonormal u, w (a degenerate cone).
void addDisc(std::vector<Eigen::Vector3d>& out, const Eigen::Vector3d& u, const Eigen::Vector3d& w,
             double radius, int segments) {
  auto rim = [&](int i) {
    const double theta = 2.0 * kPi * i / segments;
    return Eigen::Vector3d(radius * (std::cos(theta) * u + std::sin(theta) * w));
  };
  for (int i = 0; i < segments; ++i) addApexTriangle(out, rim(i), rim(i + 1));
}

Matrix toMatrix(const std::vector<Eigen::Vector3d>& points) {
  Matrix mesh(3, static_cast<long>(points.size()));
  for (size_t k = 0; k < points.size(); ++k) mesh.col(static_cast<long>(k)) = points[k];
  return mesh;
}
}  // namespace

Matrix principalRestriction(const Matrix& F, const std::vector<int>& indices) {
  requireShape(F, F.rows(), F.rows(), "F");
  // Every index is checked before any is read (ASan found F(0, 3) read for {0, 3}).
  for (int index : indices)
    if (index < 0 || index >= F.rows())
      throw Error(ErrorKind::kSize, "indices", "entry " + std::to_string(index) +
                  " is not an error coordinate 0.." + std::to_string(F.rows() - 1));
  Matrix R(indices.size(), indices.size());
  for (size_t i = 0; i < indices.size(); ++i)
    for (size_t j = 0; j < indices.size(); ++j) R(i, j) = F(indices[i], indices[j]);
  return R;
}

Matrix jumpConeMesh(const Matrix& F3, double radius, int segments, double zero_tol) {
  requireMeshArgs(F3, 3, radius, segments, "F3");
  // F₃ = V Λ Vᵀ (symmetrised; F = Fᵀ in (R-Obs)), z = Vᵀ e.
  const Eigen::SelfAdjointEigenSolver<Matrix> eig(0.5 * (F3 + F3.transpose()));
  const Vector lambda = eig.eigenvalues();
  const Matrix V = eig.eigenvectors();
  std::vector<Eigen::Vector3d> out;
  const double size = lambda.cwiseAbs().maxCoeff();
  if (size == 0.0) return toMatrix(out);  // F₃ = 0: every e is on the "cone"; nothing to draw
  std::vector<int> pos, neg, zero;
  for (int k = 0; k < 3; ++k)
    (std::abs(lambda(k)) <= zero_tol * size ? zero : lambda(k) > 0.0 ? pos : neg).push_back(k);

  if (zero.empty()) {
    if (pos.empty() || neg.empty()) return toMatrix(out);  // definite: the cone is {0}
    // The odd-sign eigenvalue λ_o is the axis: z_o = t, z_a = t c_a cos θ, z_b = t c_b sin θ
    // with c = √(|λ_o|/|λ|) gives Σ λ_k z_k² = t² (±|λ_o| ∓ |λ_o|) = 0.
    const std::vector<int>& odd = pos.size() == 1 ? pos : neg;
    const std::vector<int>& even = pos.size() == 1 ? neg : pos;
    const int o = odd[0], a = even[0], b = even[1];
    const double ca = std::sqrt(std::abs(lambda(o) / lambda(a)));
    const double cb = std::sqrt(std::abs(lambda(o) / lambda(b)));
    auto rim = [&](int i, double nappe) {
      const double theta = 2.0 * kPi * i / segments;
      const Eigen::Vector3d d = V.col(o) + ca * std::cos(theta) * V.col(a) + cb * std::sin(theta) * V.col(b);
      return Eigen::Vector3d(nappe * radius * d / d.norm());  // t chosen so ‖e‖ = radius
    };
    for (double nappe : {1.0, -1.0})
      for (int i = 0; i < segments; ++i) addApexTriangle(out, rim(i, nappe), rim(i + 1, nappe));
  } else if (zero.size() == 1) {
    if (pos.empty() || neg.empty()) return toMatrix(out);  // semidefinite: the line z_nonzero = 0
    // λ_p z_p² + λ_n z_n² = 0 with z_0 free: the planes z_p = ± √(-λ_n/λ_p) z_n.
    const int p = pos[0], n = neg[0];
    const double c = std::sqrt(-lambda(n) / lambda(p));
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d w = (V.col(n) + sign * c * V.col(p)).normalized();
      addDisc(out, V.col(zero[0]), w, radius, segments);
    }
  } else {
    addDisc(out, V.col(zero[0]), V.col(zero[1]), radius, segments);  // rank 1: the plane z_k = 0
  }
  return toMatrix(out);
}

Matrix jumpSectorFan(const Matrix& F2, double radius, int segments, double zero_tol) {
  requireMeshArgs(F2, 2, radius, segments, "F2");
  const Eigen::SelfAdjointEigenSolver<Matrix> eig(0.5 * (F2 + F2.transpose()));
  const Vector lambda = eig.eigenvalues();  // ascending: λ₁ ≤ λ₂
  const Matrix V = eig.eigenvectors();
  const double size = lambda.cwiseAbs().maxCoeff();
  std::vector<Eigen::Vector3d> out;
  auto direction = [&](double psi) {  // cos ψ v₁ + sin ψ v₂, in the z = 0 plane
    const Eigen::Vector2d d = std::cos(psi) * V.col(0) + std::sin(psi) * V.col(1);
    return Eigen::Vector3d(radius * d(0), radius * d(1), 0.0);
  };
  auto addArc = [&](double from, double to, int pieces) {
    for (int i = 0; i < pieces; ++i)
      addApexTriangle(out, direction(from + (to - from) * i / pieces),
                      direction(from + (to - from) * (i + 1) / pieces));
  };
  if (lambda(1) <= zero_tol * size) {  // F₂ ≤ 0 (including F₂ = 0): the whole disc
    addArc(0.0, 2.0 * kPi, segments);
  } else if (lambda(0) < -zero_tol * size) {
    // λ₁ < 0 < λ₂: λ₁ cos²ψ + λ₂ sin²ψ ≤ 0 ⟺ |tan ψ| ≤ √(-λ₁/λ₂), around v₁ and -v₁.
    const double half = std::atan(std::sqrt(-lambda(0) / lambda(1)));
    const int pieces = std::max(1, static_cast<int>(std::ceil(segments * half / kPi)));
    addArc(-half, half, pieces);
    addArc(kPi - half, kPi + half, pieces);
  }  // else F₂ ≥ 0: {0} or a line, zero area
  return toMatrix(out);
}

}  // namespace reset_uio
