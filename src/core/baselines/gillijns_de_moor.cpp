#include "reset_uio/core/baselines/gillijns_de_moor.h"

#include <limits>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

GillijnsDeMoor::GillijnsDeMoor(const LinearSystem& plant, double noise_sigma)
    : SampleFilter(plant, noise_sigma) {
  const int m = plant.m(), rank_D = numericalRank(plant.D), rank_CD = numericalRank(plant.C * plant.D);
  // The existence condition rank(C G) = rank(G) (Section 3), with full column rank so
  // that M_k F_k = I: every entry of d is seen in y one step later.
  if (rank_D != m || rank_CD != m)
    throw Error(ErrorKind::kRank, "D",
                "the Gillijns-De Moor filter needs rank(C D) = rank(D) = m = " + std::to_string(m) +
                    " (got rank(D) = " + std::to_string(rank_D) + ", rank(C D) = " +
                    std::to_string(rank_CD) + "); use the augmented Kalman filter instead");
  Matrix BD(plant.n(), plant.q() + m);
  BD << plant.B, plant.D;
  discretizer_ = CachedDiscretizer(plant.A, BD);  // [B_d G] = Γ₀, as SampledPlant
}

void GillijnsDeMoor::prime(const Vector& x_hat0, const Matrix& P0) {
  x_ = x_hat0;
  P_ = P0;
  d_hat_ = Vector::Zero(plant().m());
  P_d_ = Matrix::Zero(plant().m(), plant().m());
}

bool GillijnsDeMoor::start(const Vector& y) {
  const Matrix& C = plant().C;
  const Matrix R = this->R();
  const Eigen::LDLT<Matrix> S(C * P_ * C.transpose() + R);
  const Matrix K = S.solve(C * P_).transpose();  // K = P Cᵀ (C P Cᵀ + R)⁻¹
  const Vector x = x_ + K * (y - C * x_);
  const Matrix P = josephUpdate(P_, K, C, R);
  if (!x.allFinite() || !isCovariance(P)) return false;
  x_ = x;
  P_ = P;
  publish(x_, P_);
  return true;
}

bool GillijnsDeMoor::advance(double h, const Vector& u, const Vector& y) {
  const LinearSystem& s = plant();
  const long n = s.n(), p = s.p(), q = s.q(), m = s.m();
  const DiscreteStep& step = discretizer_.step(h);
  const Matrix& Phi = step.Phi;
  const Matrix G = step.Gamma0.rightCols(m);
  const Matrix& C = s.C;
  const Matrix R = this->R();
  const Matrix I = Matrix::Identity(n, n);

  // Time update (3): d_{k-1} unknown, so the prediction ignores it (w = 0: no Q).
  const Vector x_pred = Phi * x_ + step.Gamma0.leftCols(q) * u;
  Matrix P_pred = Phi * P_ * Phi.transpose();
  P_pred = 0.5 * (P_pred + P_pred.transpose());

  // Input estimation (Section 3): ỹ_k = y_k - C x̂_{k|k-1} (7) = F d_{k-1} + e_k,
  // R̃_k = Cov e_k = C P_{k|k-1} Cᵀ + R (12), d̂ by weighted least squares (13), (4).
  const Matrix Rt = C * P_pred * C.transpose() + R;
  const Eigen::LLT<Matrix> Rt_llt(Rt);  // R̃ = L Lᵀ
  if (Rt_llt.info() != Eigen::Success) return false;
  const Matrix F = C * G;
  const Matrix Fw = Rt_llt.matrixL().solve(F);  // L⁻¹ F: F whitened by R̃
  const Eigen::JacobiSVD<Matrix> svd(Fw, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vector& sv = svd.singularValues();
  // rank(C G) = m at this h (the continuous check covers every small h, not every h)
  if (m > 0 && !(sv(m - 1) > static_cast<double>(std::max(p, m)) *
                                 std::numeric_limits<double>::epsilon() * sv(0)))
    return false;
  const Matrix Vm = svd.matrixV();
  const Vector inv_sq = sv.head(m).array().square().inverse();
  const Matrix P_d = Vm * inv_sq.asDiagonal() * Vm.transpose();  // P^d = (Fᵀ R̃⁻¹ F)⁻¹
  // M = (Fᵀ R̃⁻¹ F)⁻¹ Fᵀ R̃⁻¹ = P^d (L⁻¹F)ᵀ L⁻¹  (13)
  const Matrix M = P_d * Rt_llt.matrixU().solve(Fw).transpose();
  const Vector d_hat = M * (y - C * x_pred);  // (4)

  // Measurement update (Section 4): x̂* (5) and its covariance P* (25); S* = E[x̃* vᵀ] (29).
  const Vector x_star = x_pred + G * d_hat;
  const Matrix GM = G * M;
  const Matrix I_GMC = I - GM * C;
  const Matrix P_star = I_GMC * P_pred * I_GMC.transpose() + GM * R * GM.transpose();
  const Matrix S_star = -GM * R;
  // K (32) of Theorem 8: y - C x̂* = (I - F M) ỹ has the singular covariance
  // R̃* = (I - F M) R̃ (I - F M)ᵀ (= C P* Cᵀ + R + C S* + S*ᵀ Cᵀ) of rank p - m; α = U₂ᵀ L⁻¹
  // with U₂ the left singular vectors of L⁻¹F beyond the m-th spans the rest, α F = 0.
  Matrix K = Matrix::Zero(n, p);
  const long r = p - m;
  if (r > 0) {
    const Matrix alpha = Rt_llt.matrixU().solve(svd.matrixU().rightCols(r)).transpose();  // U₂ᵀ L⁻¹
    const Matrix I_FM = Matrix::Identity(p, p) - F * M;
    const Matrix Rt_star = I_FM * Rt * I_FM.transpose();
    const Eigen::LLT<Matrix> ARA(alpha * Rt_star * alpha.transpose());  // = I_r up to rounding
    if (ARA.info() != Eigen::Success) return false;
    const Matrix V = P_star * C.transpose() + S_star;
    K = V * alpha.transpose() * ARA.solve(alpha);
  }
  const Vector x = x_star + K * (y - C * x_star);  // (6)
  // P of x̃ = (I - K C) x̃* - K v for this K (Joseph form with the correlation S*).
  const Matrix I_KC = I - K * C;
  const Matrix cross = I_KC * S_star * K.transpose();
  Matrix P = I_KC * P_star * I_KC.transpose() + K * R * K.transpose() - cross - cross.transpose();
  P = 0.5 * (P + P.transpose());
  if (!x.allFinite() || !isCovariance(P) || !d_hat.allFinite()) return false;
  x_ = x;
  P_ = P;
  d_hat_ = d_hat;
  P_d_ = P_d;
  publish(x_, P_);
  return true;
}

}  // namespace reset_uio
