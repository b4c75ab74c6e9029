#include "reset_uio/core/baselines/augmented_kalman.h"

#include <cmath>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/numerics/metrics.h"

namespace reset_uio {

namespace {

// F = [[A, D], [0, 0]]: v is a state that only its noise moves.
Matrix augmentedF(const LinearSystem& s) {
  const long n = s.n(), m = s.m();
  Matrix F = Matrix::Zero(n + m, n + m);
  F.topLeftCorner(n, n) = s.A;
  F.topRightCorner(n, m) = s.D;
  return F;
}

Matrix augmentedB(const LinearSystem& s) {
  Matrix B = Matrix::Zero(s.n() + s.m(), s.q());
  B.topRows(s.n()) = s.B;
  return B;
}

}  // namespace

void AugmentedKalmanOptions::validate() const {
  if (!(std::isfinite(q_v) && q_v > 0.0))
    throw Error(ErrorKind::kConfig, "q_v", "must be a finite intensity > 0 ((units of v)^2/s)");
  if (!(std::isfinite(v_variance0) && v_variance0 >= 0.0))
    throw Error(ErrorKind::kConfig, "v_variance0", "must be a finite variance >= 0 ((units of v)^2)");
  if (!(std::isfinite(noise_sigma) && noise_sigma >= 0.0))
    throw Error(ErrorKind::kConfig, "noise_sigma", "must be a finite std >= 0 (units of y)");
}

AugmentedKalman::AugmentedKalman(const LinearSystem& plant, const AugmentedKalmanOptions& options)
    : SampleFilter(plant, options.noise_sigma), options_(options) {
  options_.validate();
  H_ = Matrix::Zero(plant.p(), plant.n() + plant.m());
  H_.leftCols(plant.n()) = plant.C;
  discretizer_ = CachedDiscretizer(augmentedF(plant), augmentedB(plant));
}

const AugmentedKalman::Model& AugmentedKalman::model(double h) {
  const DiscreteStep& step = discretizer_.step(h);
  if (model_.Phi.size() == 0 || step.h != model_.h) {
    const long n = plant().n(), m = plant().m();
    Matrix Qc = Matrix::Zero(n + m, n + m);
    Qc.bottomRightCorner(m, m) = options_.q_v * Matrix::Identity(m, m);
    model_.h = step.h;
    model_.Phi = step.Phi;
    model_.Gamma = step.Gamma0;
    // Q_d = ∫₀ʰ e^{Fs} Qc e^{Fᵀs} ds = weightedGramian(Fᵀ, Qc, h)  (Van Loan 1978)
    model_.Q = weightedGramian(discretizer_.A().transpose(), Qc, step.h);
  }
  return model_;
}

void AugmentedKalman::prime(const Vector& x_hat0, const Matrix& P0) {
  const long n = plant().n(), m = plant().m();
  z_ = Vector::Zero(n + m);
  z_.head(n) = x_hat0;
  P_z_ = Matrix::Zero(n + m, n + m);
  P_z_.topLeftCorner(n, n) = P0;
  P_z_.bottomRightCorner(m, m) = options_.v_variance0 * Matrix::Identity(m, m);
  v_hat_ = z_.tail(m);
}

bool AugmentedKalman::update(const Vector& z_prior, const Matrix& P_prior, const Vector& y) {
  const Matrix R = this->R();
  const Matrix S = H_ * P_prior * H_.transpose() + R;  // innovation covariance
  const Eigen::LDLT<Matrix> S_ldlt(S);
  if (S_ldlt.info() != Eigen::Success) return false;
  const Matrix K = S_ldlt.solve(H_ * P_prior).transpose();  // K = P⁻Hᵀ S⁻¹ (S, P⁻ symmetric)
  const Vector z = z_prior + K * (y - H_ * z_prior);
  const Matrix P = josephUpdate(P_prior, K, H_, R);
  if (!z.allFinite() || !isCovariance(P)) return false;
  const long n = plant().n();
  z_ = z;
  P_z_ = P;
  v_hat_ = z_.tail(plant().m());
  publish(z_.head(n), P_z_.topLeftCorner(n, n));
  return true;
}

bool AugmentedKalman::start(const Vector& y) { return update(z_, P_z_, y); }

bool AugmentedKalman::advance(double h, const Vector& u, const Vector& y) {
  const Model& md = model(h);
  if (!md.Phi.allFinite() || !md.Q.allFinite()) return false;
  const Vector z_prior = md.Phi * z_ + md.Gamma * u;                     // predict
  const Matrix P_prior = md.Phi * P_z_ * md.Phi.transpose() + md.Q;
  return update(z_prior, 0.5 * (P_prior + P_prior.transpose()), y);
}

}  // namespace reset_uio
