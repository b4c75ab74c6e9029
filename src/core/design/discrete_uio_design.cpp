#include "reset_uio/core/design/discrete_uio_design.h"

#include <ceres/ceres.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/common/number_text.h"
#include "reset_uio/core/numerics/discretization.h"
#include "core/numerics/lyapunov.h"
#include "core/numerics/pole_placement.h"
#include "core/numerics/riccati.h"

namespace reset_uio {

namespace {

Matrix identityOr(const Matrix& W, long n) { return W.size() ? W : Matrix::Identity(n, n); }

void requireSchur(const Matrix& N, const std::string& what) {
  if (!isSchur(N))
    throw Error(ErrorKind::kNotHurwitz, "N",
                what + " is not Schur (spectral radius " + formatShort(spectralRadius(N)) +
                    " >= 1): choose another gain K");
}

// (MV-gain_d): the gain that minimises the steady trace cov(ε), from the filter DARE with
// the cross term of the correlated noise (−K w_k through J, −MΦE w_k through the flow).
Matrix minVarianceGain(const Matrix& MPhi, const Matrix& C, const Matrix& E, const Matrix& R_w) {
  const long p = C.rows();
  const Matrix J = Matrix::Identity(p, p) + C * E;  // J = I + CE, J C Γ_v = 0
  const Matrix AE = MPhi * E;
  const Matrix Q_c = AE * R_w * AE.transpose();
  // R_c = J R_w Jᵀ has rank p - m (J CΓ_v = 0): the m directions of y that carry v say
  // nothing of ε. SB02OD's pencil then has eigenvalues at infinity that it cannot always
  // separate, so R_c gets a floor of 1e-10 of R_w's scale: the gain moves by O(1e-10) in
  // relative terms, far below what any σ is known to (the tests check the optimality).
  const double floor = 1e-10 * R_w.trace() / static_cast<double>(p);
  const Matrix R_c = J * R_w * J.transpose() + floor * Matrix::Identity(p, p);
  const Matrix S_c = AE * R_w * J.transpose();
  const Matrix P = solveDare(MPhi.transpose(), C.transpose(), Q_c, R_c, S_c).X;
  const Matrix innovation = C * P * C.transpose() + R_c;
  const Matrix cross = MPhi * P * C.transpose() + S_c;
  return innovation.completeOrthogonalDecomposition().solve(cross.transpose()).transpose();
}

// Every eigenvalue of N = MΦ - KC at 0 where (C, MΦ) lets it move (SB01BD on the dual pair).
Matrix deadbeatGain(const Matrix& MPhi, const Matrix& C, std::vector<std::string>& warnings) {
  const long n = MPhi.rows();
  const PolePlacement pp =
      placePolesDiscrete(MPhi.transpose(), C.transpose(), std::vector<double>(n, 0.0));
  if (pp.uncontrollable > 0)
    warnings.push_back("deadbeat: " + std::to_string(pp.uncontrollable) +
                       " eigenvalue(s) of M*Phi are not seen by y and keep their place");
  if (pp.unstable_steps > 0)
    warnings.push_back("deadbeat: SLICOT SB01BD reports " + std::to_string(pp.unstable_steps) +
                       " numerically sensitive assignment step(s)");
  return -pp.F.transpose();  // Nᵀ = (MΦ)ᵀ + Cᵀ F ⇒ K = -Fᵀ
}

// trace cov(e) of the minimum-variance gain at a given Y (E, M, K all follow Y); false where
// the design does not exist there (CΓ_v conditioning, detectability, the DARE, N Schur).
bool minVarianceTrace(const LinearSystem& sys_d, const Matrix& Y, const Matrix& R_w, double* trace) {
  try {
    const Matrix E = uioE(sys_d, Y);
    const long n = sys_d.n();
    const Matrix MPhi = (Matrix::Identity(n, n) + E * sys_d.C) * sys_d.A;
    if (!isDetectableDiscrete(MPhi, sys_d.C)) return false;
    const CuioDesign d = discreteCuioFromGain(sys_d, Y, E, minVarianceGain(MPhi, sys_d.C, E, R_w));
    if (!(spectralRadius(d.N) < 1.0 - 1e-9)) return false;
    *trace = discreteErrorCovariance(d, sys_d.C, R_w).trace();
    return std::isfinite(*trace);
  } catch (const Error&) {
    return false;
  }
}

// J(Y) = trace cov(e) with K = K*(Y) of (MV-gain_d), gradient by central differences (n·p
// entries, each a DARE and a Stein equation: cheap at the sizes a UIO has).
class MinVarianceYCost : public ceres::FirstOrderFunction {
 public:
  MinVarianceYCost(const LinearSystem& sys_d, const Matrix& R_w) : sys_d_(sys_d), R_w_(R_w) {}
  bool Evaluate(const double* y, double* cost, double* gradient) const override {
    const Matrix Y = Eigen::Map<const Matrix>(y, sys_d_.n(), sys_d_.p());
    if (!minVarianceTrace(sys_d_, Y, R_w_, cost)) return false;
    if (!gradient) return true;
    for (long i = 0; i < Y.size(); ++i) {
      const double step = 1e-6 * std::max(1.0, std::abs(Y(i)));
      Matrix Yp = Y, Ym = Y;
      Yp(i) += step;
      Ym(i) -= step;
      double jp = 0.0, jm = 0.0;
      if (!minVarianceTrace(sys_d_, Yp, R_w_, &jp) || !minVarianceTrace(sys_d_, Ym, R_w_, &jm)) return false;
      gradient[i] = (jp - jm) / (2.0 * step);
    }
    return true;
  }
  int NumParameters() const override { return static_cast<int>(sys_d_.n() * sys_d_.p()); }

 private:
  LinearSystem sys_d_;
  Matrix R_w_;
};

// The Y of least trace cov(e) from one start (L-BFGS, as the continuous gain optimiser);
// false if the start itself has no design.
bool descendY(const LinearSystem& sys_d, const Matrix& R_w, Matrix Y, Matrix* best, double* best_trace) {
  double start = 0.0;
  if (!minVarianceTrace(sys_d, Y, R_w, &start)) return false;
  ceres::GradientProblem problem(new MinVarianceYCost(sys_d, R_w));
  ceres::GradientProblemSolver::Options options;
  options.line_search_direction_type = ceres::LBFGS;
  options.max_num_iterations = 200;
  options.function_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  ceres::GradientProblemSolver::Summary summary;
  const Matrix Y_start = Y;
  ceres::Solve(options, problem, Y.data(), &summary);
  double trace = start;
  if (!summary.IsSolutionUsable() || !minVarianceTrace(sys_d, Y, R_w, &trace) || trace > start) {
    trace = start;  // never a worse Y than the start
    Y = Y_start;
  }
  if (trace < *best_trace) {
    *best_trace = trace;
    *best = Y;
  }
  return true;
}

}  // namespace

Matrix minVarianceY(const LinearSystem& sys, double h, const Matrix& Y_start, const Vector& noise_sigma) {
  const LinearSystem sys_d = zohDiscretize(sys, h);
  requireShape(Y_start, sys.n(), sys.p(), "Y");
  requireFinite(Y_start, "Y");
  const Matrix R_w = noiseCovariance(noise_sigma, sys.p(), "uio/gain/noise_sigma");
  Matrix best = Y_start;
  double best_trace = std::numeric_limits<double>::infinity();
  const bool from_start = descendY(sys_d, R_w, Y_start, &best, &best_trace);
  const bool from_zero = descendY(sys_d, R_w, Matrix::Zero(sys.n(), sys.p()), &best, &best_trace);
  if (!from_start && !from_zero)
    throw Error(ErrorKind::kDetectability, "Y",
                "no minimum-variance discrete UIO from the given Y nor from Y = 0: (C, M*Phi) is not "
                "detectable or N is not Schur there");
  return best;
}

Matrix noiseCovariance(const Vector& noise_sigma, int p, const std::string& field) {
  if (noise_sigma.size() != 1 && noise_sigma.size() != p)
    throw Error(ErrorKind::kSize, field,
                "needs 1 or " + std::to_string(p) + " entries (one sigma per output), got " +
                    std::to_string(noise_sigma.size()));
  Vector s = noise_sigma.size() == 1 ? Vector::Constant(p, noise_sigma(0)) : noise_sigma;
  for (long j = 0; j < s.size(); ++j)
    if (!std::isfinite(s(j)) || !(s(j) > 0.0))
      throw Error(std::isfinite(s(j)) ? ErrorKind::kConfig : ErrorKind::kNonFinite,
                  field + "[" + std::to_string(j) + "]", "must be finite and > 0");
  return s.array().square().matrix().asDiagonal();  // R_w = diag(σ_j²)
}

CuioDesign discreteCuioFromGain(const LinearSystem& sys_d, const Matrix& Y, const Matrix& E,
                                const Matrix& K) {
  CuioDesign d = cuioMatrices(sys_d, Y, E, K);  // (UIO-Cond_d): N = MΦ - KC, G = MΓ_u, L = KJ - MΦE
  requireSchur(d.N, "N = M*Phi - K*C");
  return d;
}

CuioDesign designDiscreteCuio(const LinearSystem& sys, double h, const Matrix& Y_given,
                              const DiscreteGainSpec& gain) {
  const LinearSystem sys_d = zohDiscretize(sys, h);  // Φ, Γ_u, Γ_v at h
  const bool choose_Y = gain.method == DiscreteGainSpec::Method::kMinVariance && gain.choose_Y;
  const Matrix Y = choose_Y ? minVarianceY(sys, h, Y_given, gain.noise_sigma) : Y_given;
  const Matrix E = uioE(sys_d, Y);                    // (UIO-Cond_d): rank CΓ_v = rank Γ_v
  const int n = sys.n(), p = sys.p();
  const Matrix MPhi = (Matrix::Identity(n, n) + E * sys.C) * sys_d.A;
  if (!isDetectableDiscrete(MPhi, sys.C))
    throw Error(ErrorKind::kDetectability, "(C, M*Phi)",
                "is not detectable (discrete PBH test): a mode of M*Phi with |λ| >= 1 is invisible in y");
  std::vector<std::string> warnings;
  Matrix K;
  switch (gain.method) {
    case DiscreteGainSpec::Method::kGiven:
      K = gain.K;
      break;
    case DiscreteGainSpec::Method::kLqr: {
      const Matrix Q = identityOr(gain.Q, n), R = identityOr(gain.R, p);
      requireShape(Q, n, n, "uio/gain/Q");
      requireShape(R, p, p, "uio/gain/R");
      const Matrix X = solveDare(MPhi.transpose(), sys.C.transpose(), Q, R).X;  // dual DARE
      K = MPhi * X * sys.C.transpose() * (R + sys.C * X * sys.C.transpose()).inverse();
      break;
    }
    case DiscreteGainSpec::Method::kMinVariance:
      K = minVarianceGain(MPhi, sys.C, E, noiseCovariance(gain.noise_sigma, p, "uio/gain/noise_sigma"));
      break;
    case DiscreteGainSpec::Method::kDeadbeat:
      K = deadbeatGain(MPhi, sys.C, warnings);
      break;
  }
  CuioDesign d = discreteCuioFromGain(sys_d, Y, E, K);
  verifyCuioIdentities(sys_d, d);  // MΓ_v = 0, LC - MΦ + NM = 0 on the sampled plant
  d.warnings = warnings;
  return d;
}

CuioDesign discreteCuioAt(const LinearSystem& sys, const CuioDesign& d, double h) {
  const LinearSystem sys_h = zohDiscretize(sys, h);
  CuioDesign out = discreteCuioFromGain(sys_h, d.Y, d.E, d.K);
  const double md = (out.M * sys_h.D).norm() / std::max(1e-300, out.M.norm() * sys_h.D.norm());
  if (md > kCuioIdentityTolerance)
    out.warnings.push_back("at h = " + formatShort(h) + " s, |M Gamma_v(h)|/(|M||Gamma_v(h)|) = " +
                           formatShort(md) + ": v leaks into the error at this period");
  return out;
}

Matrix discreteErrorCovariance(const CuioDesign& d, const Matrix& C, const Matrix& R_w) {
  const long p = C.rows();
  requireShape(R_w, p, p, "R_w");
  requireFinite(R_w, "R_w");
  requireSchur(d.N, "N");
  const Matrix Q = d.L * R_w * d.L.transpose();
  const Matrix P_eps = solveDiscreteLyapunov(d.N, 0.5 * (Q + Q.transpose()), "error covariance").X;
  return P_eps + d.E * R_w * d.E.transpose();  // cov(e) = P_ε + E R_w Eᵀ, e_k = ε_k - E w_k
}

}  // namespace reset_uio
