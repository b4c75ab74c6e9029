// Meshes of the jump set J = {e | eᵀ F e ≤ 0} of (R-Obs) (sector_cone.h): every vertex of
// the 3-D cone mesh lies on eᵀ F₃ e = 0, the 2-D fan covers exactly {eᵀ F₂ e ≤ 0} of the
// inscribed disc, on the paper's printed F (Section Simulation) and on other signatures.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/observer/sector_cone.h"

namespace reset_uio {
namespace {

Matrix paperF() {  // config/paper_example_observer.yaml, reset/F
  Matrix F(3, 3);
  F << -0.4090, 0.2892, 0.4246, 0.2892, 0.7555, 0.7758, 0.4246, 0.7758, 0.9560;
  return F;
}

Matrix rotated(const Eigen::Vector3d& lambda, unsigned seed) {  // Q diag(λ) Qᵀ, Q random orthogonal
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Matrix R(3, 3);
  for (long k = 0; k < 9; ++k) R(k) = normal(rng);
  const Matrix Q = Eigen::HouseholderQR<Matrix>(R).householderQ();
  return Q * lambda.asDiagonal() * Q.transpose();
}

void expectOnCone(const Matrix& F3, const Matrix& mesh, double radius) {
  ASSERT_EQ(mesh.rows(), 3);
  ASSERT_EQ(mesh.cols() % 3, 0);
  for (long k = 0; k < mesh.cols(); ++k) {
    const Eigen::Vector3d v = mesh.col(k);
    EXPECT_LE(std::abs(v.dot(F3 * v)), 1e-9 * v.squaredNorm()) << "vertex " << k;
    EXPECT_LE(v.norm(), radius * (1.0 + 1e-12)) << "vertex " << k;
  }
}

TEST(SectorCone, PrincipalRestrictionPicksRowsAndColumns) {
  const Matrix R = principalRestriction(paperF(), {2, 0});
  EXPECT_DOUBLE_EQ(R(0, 0), 0.9560);
  EXPECT_DOUBLE_EQ(R(0, 1), 0.4246);
  EXPECT_DOUBLE_EQ(R(1, 1), -0.4090);
  EXPECT_THROW(principalRestriction(paperF(), {0, 3}), Error);
}

TEST(SectorCone, PaperConeVerticesSatisfyTheQuadric) {
  const Matrix F = paperF();  // eigenvalues ≈ -0.535, 0.080, 1.758: one odd sign (negative)
  const double radius = 2.5;
  const Matrix mesh = jumpConeMesh(F, radius, 48);
  EXPECT_EQ(mesh.cols(), 2 * 48 * 3);  // two nappes, 48 triangles each
  expectOnCone(F, mesh, radius);
  for (long k = 0; k < mesh.cols(); k += 3) {  // apex at 0, rim on the sphere ‖e‖ = radius
    EXPECT_EQ(mesh.col(k).norm(), 0.0);
    EXPECT_NEAR(mesh.col(k + 1).norm(), radius, 1e-12);
    EXPECT_NEAR(mesh.col(k + 2).norm(), radius, 1e-12);
  }
  // The two nappes are point reflections: the rim of one is minus the rim of the other.
  const long half = mesh.cols() / 2;
  EXPECT_LE((mesh.leftCols(half) + mesh.rightCols(half)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SectorCone, RandomIndefiniteSignaturesStayOnTheCone) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    const double s = seed % 2 ? 1.0 : -1.0;  // (+,+,-) and (-,-,+)
    const Matrix F = rotated(Eigen::Vector3d(s * (0.1 + seed), s * 2.0, -s * 0.7), seed);
    expectOnCone(F, jumpConeMesh(F, 1.0 + seed, 32), 1.0 + seed);
  }
}

TEST(SectorCone, DegenerateAndDefiniteCases) {
  // Rank 2 indefinite: two planes (two discs); rank 1: one plane; definite / rank-2
  // semidefinite: only 0 or a line, nothing to draw.
  const Matrix planes = rotated(Eigen::Vector3d(1.5, 0.0, -0.4), 3);
  const Matrix two_discs = jumpConeMesh(planes, 1.0, 16);
  EXPECT_EQ(two_discs.cols(), 2 * 16 * 3);
  expectOnCone(planes, two_discs, 1.0);
  const Matrix plane = rotated(Eigen::Vector3d(0.0, -2.0, 0.0), 4);
  const Matrix disc = jumpConeMesh(plane, 1.0, 16);
  EXPECT_EQ(disc.cols(), 16 * 3);
  expectOnCone(plane, disc, 1.0);
  EXPECT_EQ(jumpConeMesh(rotated(Eigen::Vector3d(1, 2, 3), 5), 1.0).cols(), 0);
  EXPECT_EQ(jumpConeMesh(-rotated(Eigen::Vector3d(1, 2, 3), 6), 1.0).cols(), 0);
  EXPECT_EQ(jumpConeMesh(rotated(Eigen::Vector3d(1, 0, 3), 7), 1.0).cols(), 0);
  EXPECT_THROW(jumpConeMesh(Matrix::Identity(2, 2), 1.0), Error);
  EXPECT_THROW(jumpConeMesh(paperF(), 0.0), Error);
  EXPECT_THROW(jumpConeMesh(paperF(), 1.0, 2), Error);
}

// Is p inside the (closed) triangle (a, b, c) of the z = 0 plane?
bool inTriangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                const Eigen::Vector2d& c) {
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
  const bool has_neg = d1 < 0 || d2 < 0 || d3 < 0, has_pos = d1 > 0 || d2 > 0 || d3 > 0;
  return !(has_neg && has_pos);
}

bool inFan(const Matrix& fan, const Eigen::Vector2d& p) {
  for (long k = 0; k < fan.cols(); k += 3)
    if (inTriangle(p, fan.col(k).head<2>(), fan.col(k + 1).head<2>(), fan.col(k + 2).head<2>()))
      return true;
  return false;
}

// Samples the disc strictly inside the fan's inscribed polygon and away from the boundary
// rays (where eᵀF₂e ≈ 0 rounding decides): in the fan ⟺ eᵀ F₂ e ≤ 0.
void expectFanIsSector(const Matrix& F2, double radius, int segments, unsigned seed) {
  const Matrix fan = jumpSectorFan(F2, radius, segments);
  ASSERT_EQ(fan.rows(), 3);
  ASSERT_EQ(fan.cols() % 3, 0);
  if (fan.cols() > 0) EXPECT_LE(fan.row(2).cwiseAbs().maxCoeff(), 0.0);  // in the z = 0 plane
  for (long k = 0; k < fan.cols(); ++k) EXPECT_LE(fan.col(k).norm(), radius * (1.0 + 1e-12));
  const double inner = 0.999 * radius * std::cos(3.14159265358979323846 / segments);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-inner, inner);
  int tested = 0;
  while (tested < 4000) {
    const Eigen::Vector2d e(uniform(rng), uniform(rng));
    const double q = e.dot(F2 * e);
    if (e.norm() > inner || std::abs(q) <= 1e-6 * e.squaredNorm()) continue;
    ++tested;
    EXPECT_EQ(inFan(fan, e), q <= 0.0) << "e = " << e.transpose() << ", eᵀF₂e = " << q;
  }
}

TEST(SectorCone, PaperFanCoversExactlyTheJumpSector) {
  const Matrix F = paperF();
  expectFanIsSector(principalRestriction(F, {0, 1}), 2.0, 64, 1);  // λ ≈ -0.477, 0.823
  expectFanIsSector(principalRestriction(F, {0, 2}), 0.5, 64, 2);
  expectFanIsSector(principalRestriction(F, {1, 2}), 1.0, 64, 3);  // positive definite: empty
  EXPECT_EQ(jumpSectorFan(principalRestriction(F, {1, 2}), 1.0).cols(), 0);
}

TEST(SectorCone, FanSignatures) {
  Matrix F2(2, 2);
  F2 << -1.0, 0.3, 0.3, -0.5;  // negative definite: the whole disc
  expectFanIsSector(F2, 1.0, 32, 4);
  EXPECT_EQ(jumpSectorFan(F2, 1.0, 32).cols(), 32 * 3);
  F2 << 0.2, 1.0, 1.0, -3.0;   // indefinite, narrow and wide sectors
  expectFanIsSector(F2, 3.0, 32, 5);
  expectFanIsSector(-F2, 3.0, 32, 6);
  F2 << 1.0, 0.0, 0.0, 0.0;    // semidefinite: the line e₁ = 0, area zero
  EXPECT_EQ(jumpSectorFan(F2, 1.0).cols(), 0);
  EXPECT_EQ(jumpSectorFan(Matrix::Zero(2, 2), 1.0, 16).cols(), 16 * 3);  // F₂ = 0: all of J
  EXPECT_THROW(jumpSectorFan(paperF(), 1.0), Error);
}

}  // namespace
}  // namespace reset_uio
