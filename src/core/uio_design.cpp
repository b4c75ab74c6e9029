#include "reset_uio/core/uio_design.h"

#include "reset_uio/core/errors.h"
#include "reset_uio/core/gain_optimizer.h"
#include "reset_uio/core/riccati.h"

namespace reset_uio {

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
  const Matrix CDpinv = (CD.transpose() * CD).ldlt().solve(CD.transpose());  // (CD)⁺
  return -sys.D * CDpinv + Y * (Matrix::Identity(p, p) - CD * CDpinv);
}

Matrix lqrObserverGain(const Matrix& MA, const Matrix& C, const Matrix& Q, const Matrix& R) {
  // Dual LQR: X solves the CARE for ((MA)ᵀ, Cᵀ, Q, R); K = X Cᵀ R⁻¹.
  const CareSolution care = solveCare(MA.transpose(), C.transpose(), Q, R);
  return care.X * C.transpose() * R.llt().solve(Matrix::Identity(R.rows(), R.cols()));
}

CuioDesign cuioFromGain(const LinearSystem& sys, const Matrix& Y, const Matrix& E,
                        const Matrix& K) {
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
  if (!isHurwitz(d.N))
    throw Error(ErrorKind::kNotHurwitz, "N",
                "N = MA - KC is not Hurwitz (max Re λ = " + std::to_string(spectralAbscissa(d.N)) +
                    "): choose another gain K");
  return d;
}

CuioDesign designCuio(const LinearSystem& sys, const Matrix& Y, const GainSpec& gain) {
  const Matrix E = uioE(sys, Y);
  const int n = sys.n(), p = sys.p();
  const Matrix M = Matrix::Identity(n, n) + E * sys.C;
  const double md = (M * sys.D).norm();
  if (md > 1e-9 * std::max(1.0, sys.D.norm()))  // (UIO-Cond): MD = 0
    throw Error(ErrorKind::kRank, "M*D", "is not zero (" + std::to_string(md) + ")");
  const Matrix MA = M * sys.A;
  if (!isDetectable(MA, sys.C))
    throw Error(ErrorKind::kDetectability, "(C, MA)",
                "is not detectable (PBH test): an unstable mode of MA is invisible in y");
  switch (gain.method) {
    case GainSpec::Method::kGiven:
      return cuioFromGain(sys, Y, E, gain.K);
    case GainSpec::Method::kLqr: {
      const Matrix Q = gain.Q.size() ? gain.Q : Matrix::Identity(n, n);
      const Matrix R = gain.R.size() ? gain.R : Matrix::Identity(p, p);
      requireShape(Q, n, n, "uio/gain/Q");
      requireShape(R, p, p, "uio/gain/R");
      return cuioFromGain(sys, Y, E, lqrObserverGain(MA, sys.C, Q, R));
    }
    case GainSpec::Method::kOptimal: {
      // Ceres minimisation of J(K) = trace(X W₀) + w trace Σ from the LQR gain (gain_optimizer.h).
      if (!(gain.weight * gain.noise_sigma * gain.noise_sigma > 0.0))
        throw Error(ErrorKind::kConfig, "uio/gain/noise_sigma",
                    "method optimal needs noise_sigma > 0 and weight > 0: without the noise "
                    "term J0 has no minimiser and K runs off to infinity");
      const Matrix K_lqr =
          lqrObserverGain(MA, sys.C, gain.Q.size() ? gain.Q : Matrix::Identity(n, n),
                          gain.R.size() ? gain.R : Matrix::Identity(p, p));
      const Matrix W0 = initialErrorMoment(gain.x_hat0.size() ? gain.x_hat0 : Vector::Zero(n),
                                           gain.initial_lower, gain.initial_upper,
                                           gain.initial_vertices);
      const GainObjective objective(sys, E, W0, gain.noise_sigma, gain.weight);
      return cuioFromGain(sys, Y, E, optimizeObserverGain(objective, K_lqr).K);
    }
  }
  throw Error(ErrorKind::kConfig, "uio/gain/method", "unknown gain method");
}

}  // namespace reset_uio
