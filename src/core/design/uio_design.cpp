#include "reset_uio/core/design/uio_design.h"

#include <Eigen/SVD>
#include <cmath>
#include <limits>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/design/gain_optimizer.h"
#include "reset_uio/core/common/number_text.h"
#include "core/numerics/riccati.h"

namespace reset_uio {

namespace {

double conditionOf(const Eigen::JacobiSVD<Matrix>& svd) {
  const auto& sv = svd.singularValues();
  if (sv.size() == 0) return std::numeric_limits<double>::infinity();
  const double smin = sv(sv.size() - 1);
  return smin > 0.0 ? sv(0) / smin : std::numeric_limits<double>::infinity();
}

}  // namespace

double conditionCD(const LinearSystem& sys) {
  return conditionOf(Eigen::JacobiSVD<Matrix>(sys.C * sys.D));
}

CuioResiduals cuioResiduals(const LinearSystem& sys, const CuioDesign& d) {
  auto ratio = [](double num, double den) { return den > 0.0 ? num / den : num; };
  CuioResiduals r;
  r.md = ratio((d.M * sys.D).norm(), d.M.norm() * sys.D.norm());
  const double scale =
      d.L.norm() * sys.C.norm() + d.M.norm() * sys.A.norm() + d.N.norm() * d.M.norm();
  r.lc = ratio((d.L * sys.C - d.M * sys.A + d.N * d.M).norm(), scale);
  return r;
}

void verifyCuioIdentities(const LinearSystem& sys, const CuioDesign& d) {
  const CuioResiduals r = cuioResiduals(sys, d);
  if (!(r.md <= kCuioIdentityTolerance))  // also catches NaN
    throw Error(ErrorKind::kRank, "M*D",
                "MD = 0 fails after the design: |MD|/(|M||D|) = " + formatShort(r.md) + " > " +
                    formatShort(kCuioIdentityTolerance) + " (E = -D(CD)^+ + ... is numerically wrong)");
  if (!(r.lc <= kCuioIdentityTolerance))
    throw Error(ErrorKind::kSolver, "L*C - M*A + N*M",
                "the error identity e' = Ne fails after the design: relative residual " +
                    formatShort(r.lc) + " > " + formatShort(kCuioIdentityTolerance));
}

Matrix uioE(const LinearSystem& sys, const Matrix& Y) {
  sys.validate();
  const int n = sys.n(), p = sys.p(), m = sys.m();
  requireShape(Y, n, p, "Y");
  requireFinite(Y, "Y");
  if (m < 1) throw Error(ErrorKind::kSize, "D", "needs at least one unknown-input column");
  if (numericalRank(sys.D) != m)
    throw Error(ErrorKind::kRank, "D", "must have full column rank (rank " +
                                           std::to_string(numericalRank(sys.D)) + " < " +
                                           std::to_string(m) + " columns)");
  const Matrix CD = sys.C * sys.D;
  if (numericalRank(CD) != m)  // (UIO-Cond): rank(CD) = rank(D)
    throw Error(ErrorKind::kRank, "C*D",
                "rank(CD) = " + std::to_string(numericalRank(CD)) + " but rank(D) = " +
                    std::to_string(m) + ": the unknown input is not seen by y, no UIO exists");
  const double cond = conditionOf(Eigen::JacobiSVD<Matrix>(CD));
  if (!(cond <= kCdMaxCondition))
    throw Error(ErrorKind::kRank, "C*D",
                "is numerically rank deficient: condition number " + formatShort(cond) + " > " +
                    formatShort(kCdMaxCondition) + "; (CD)^+ and E = -D(CD)^+ + ... would be unreliable");
  // (CD)⁺ by the normal equations, kept on purpose: what the observer needs is MD = 0,
  // i.e. (CD)⁺CD = I, and (CDᵀCD)⁻¹(CDᵀCD) stays ≈ I even at cond(CD) 1e10, where an SVD or
  // QR pseudo-inverse leaves |MD|/(|M||D|) ≈ 1e-6 (doc/readme/robustness.md). Either way
  // designCuio re-verifies MD = 0 and refuses beyond kCuioIdentityTolerance.
  const Matrix CDpinv = (CD.transpose() * CD).ldlt().solve(CD.transpose());
  return -sys.D * CDpinv + Y * (Matrix::Identity(p, p) - CD * CDpinv);
}

Matrix lqrObserverGain(const Matrix& MA, const Matrix& C, const Matrix& Q, const Matrix& R) {
  // Dual LQR: X solves the CARE for ((MA)ᵀ, Cᵀ, Q, R); K = X Cᵀ R⁻¹.
  const CareSolution care = solveCare(MA.transpose(), C.transpose(), Q, R);
  return care.X * C.transpose() * R.llt().solve(Matrix::Identity(R.rows(), R.cols()));
}

CuioDesign cuioMatrices(const LinearSystem& sys, const Matrix& Y, const Matrix& E, const Matrix& K) {
  const int n = sys.n(), p = sys.p();
  requireShape(K, n, p, "K");
  requireFinite(K, "K");
  CuioDesign d;
  d.Y = Y;
  d.E = E;
  d.M = Matrix::Identity(n, n) + E * sys.C;                          // M = I + EC
  d.K = K;
  d.N = d.M * sys.A - K * sys.C;                                     // N = MA - KC
  d.G = d.M * sys.B;                                                 // G = MB
  d.L = K * (Matrix::Identity(p, p) + sys.C * E) - d.M * sys.A * E;  // L = K(I+CE) - MAE
  return d;
}

CuioDesign cuioFromGain(const LinearSystem& sys, const Matrix& Y, const Matrix& E,
                        const Matrix& K) {
  CuioDesign d = cuioMatrices(sys, Y, E, K);
  if (!isHurwitz(d.N))
    throw Error(ErrorKind::kNotHurwitz, "N",
                "N = MA - KC is not Hurwitz (max Re λ = " + std::to_string(spectralAbscissa(d.N)) +
                    "): choose another gain K");
  return d;
}

CuioDesign lqrCuio(const LinearSystem& sys, const Matrix& Y, const GainSpec& weights) {
  GainSpec lqr;  // method kLqr
  lqr.Q = weights.Q;
  lqr.R = weights.R;
  return designCuio(sys, Y, lqr);
}

CuioDesign designCuio(const LinearSystem& sys, const Matrix& Y, const GainSpec& gain) {
  const Matrix E = uioE(sys, Y);
  const int n = sys.n(), p = sys.p();
  const Matrix M = Matrix::Identity(n, n) + E * sys.C;
  const double md = (M * sys.D).norm() / std::max(1e-300, M.norm() * sys.D.norm());
  if (!(md <= kCuioIdentityTolerance))  // (UIO-Cond): MD = 0, relative to |M||D|
    throw Error(ErrorKind::kRank, "M*D",
                "is not zero: |MD|/(|M||D|) = " + formatShort(md) + " > " + formatShort(kCuioIdentityTolerance));
  std::vector<std::string> warnings;
  const double cond = conditionCD(sys);
  if (cond > kCdWarnCondition)
    warnings.push_back("C*D is ill-conditioned: condition number " + formatShort(cond) + " > " +
                       formatShort(kCdWarnCondition) + " (E and M lose about " +
                       std::to_string(static_cast<int>(std::log10(cond))) + " digits)");
  auto finish = [&](CuioDesign d) {
    verifyCuioIdentities(sys, d);
    d.warnings = warnings;
    return d;
  };
  const Matrix MA = M * sys.A;
  if (!isDetectable(MA, sys.C))
    throw Error(ErrorKind::kDetectability, "(C, MA)",
                "is not detectable (PBH test): an unstable mode of MA is invisible in y");
  switch (gain.method) {
    case GainSpec::Method::kGiven:
      return finish(cuioFromGain(sys, Y, E, gain.K));
    case GainSpec::Method::kLqr: {
      const Matrix Q = gain.Q.size() ? gain.Q : Matrix::Identity(n, n);
      const Matrix R = gain.R.size() ? gain.R : Matrix::Identity(p, p);
      requireShape(Q, n, n, "uio/gain/Q");
      requireShape(R, p, p, "uio/gain/R");
      return finish(cuioFromGain(sys, Y, E, lqrObserverGain(MA, sys.C, Q, R)));
    }
    case GainSpec::Method::kOptimal: {
      // Ceres minimisation of J(K) = trace(X W₀) + w trace Σ from the LQR gain (gain_optimizer.h).
      if (!(gain.weight * gain.noise_sigma * gain.noise_sigma > 0.0))
        throw Error(ErrorKind::kConfig, "uio/gain/noise_sigma",
                    "method optimal needs noise_sigma > 0 and weight > 0: without the noise "
                    "term J0 has no minimiser and K runs off to infinity");
      const Matrix W0 = initialErrorMoment(gain.x_hat0.size() ? gain.x_hat0 : Vector::Zero(n),
                                           gain.initial_lower, gain.initial_upper,
                                           gain.initial_vertices);
      const Matrix K = optimalGainFromLqr(sys, lqrCuio(sys, Y, gain), W0, gain.noise_sigma, gain.weight).K;
      return finish(cuioFromGain(sys, Y, E, K));
    }
  }
  throw Error(ErrorKind::kConfig, "uio/gain/method", "unknown gain method");
}

}  // namespace reset_uio
