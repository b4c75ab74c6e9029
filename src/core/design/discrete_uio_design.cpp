#include "reset_uio/core/design/discrete_uio_design.h"

#include <ceres/ceres.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/common/number_text.h"
#include "reset_uio/core/design/gain_optimizer.h"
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
  const double mean_variance = R_w.trace() / static_cast<double>(p);
  const Matrix Q_c = AE * R_w * AE.transpose();
  // R_c = J R_w Jᵀ has rank p - m (J CΓ_v = 0): the m directions of y that carry v say
  // nothing of ε. SB02OD's pencil then has eigenvalues at infinity that it cannot always
  // separate, so R_c gets a floor of 1e-10 of R_w's scale: the gain moves by O(1e-10) in
  // relative terms, far below what any σ is known to (the tests check the optimality).
  const double floor = 1e-10 * mean_variance;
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

// L-BFGS of Ceres on a cost it then owns, from x in place (the design's two searches).
ceres::GradientProblemSolver::Summary minimise(ceres::FirstOrderFunction* cost, double* x, int iterations) {
  ceres::GradientProblem problem(cost);
  ceres::GradientProblemSolver::Options options;
  options.line_search_direction_type = ceres::LBFGS;
  options.max_num_iterations = iterations;
  options.function_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(options, problem, x, &summary);
  return summary;
}

// trace cov(e) at R_w of the minimum-variance gain at a given Y (E, M, K all follow Y);
// false where the design does not exist there (CΓ_v conditioning, detectability, the DARE,
// N Schur).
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
  MinVarianceYCost(const LinearSystem& sys_d, const Matrix& R_w) : sys_d_(sys_d), noise_(R_w) {}
  bool Evaluate(const double* y, double* cost, double* gradient) const override {
    const Matrix Y = Eigen::Map<const Matrix>(y, sys_d_.n(), sys_d_.p());
    if (!minVarianceTrace(sys_d_, Y, noise_, cost)) return false;
    if (!gradient) return true;
    for (long i = 0; i < Y.size(); ++i) {
      const double step = 1e-6 * std::max(1.0, std::abs(Y(i)));
      Matrix Yp = Y, Ym = Y;
      Yp(i) += step;
      Ym(i) -= step;
      double jp = 0.0, jm = 0.0;
      if (!minVarianceTrace(sys_d_, Yp, noise_, &jp) || !minVarianceTrace(sys_d_, Ym, noise_, &jm)) return false;
      gradient[i] = (jp - jm) / (2.0 * step);
    }
    return true;
  }
  int NumParameters() const override { return static_cast<int>(sys_d_.n() * sys_d_.p()); }

 private:
  LinearSystem sys_d_;
  Matrix noise_;  // R_w
};

// The Y of least trace cov(e) from one start (L-BFGS, as the continuous gain optimiser);
// false if the start itself has no design.
bool descendY(const LinearSystem& sys_d, const Matrix& noise, Matrix Y, Matrix* best, double* best_trace) {
  double start = 0.0;
  if (!minVarianceTrace(sys_d, Y, noise, &start)) return false;
  const Matrix Y_start = Y;
  const ceres::GradientProblemSolver::Summary summary =
      minimise(new MinVarianceYCost(sys_d, noise), Y.data(), 200);
  double trace = start;
  if (!summary.IsSolutionUsable() || !minVarianceTrace(sys_d, Y, noise, &trace) || trace > start) {
    trace = start;  // never a worse Y than the start
    Y = Y_start;
  }
  if (trace < *best_trace) {
    *best_trace = trace;
    *best = Y;
  }
  return true;
}

// (Opt-gain_d): J(Y, K) = h·trace Stein(N, W₀) + w·trace cov(e); false where (Y, K) has no
// design (N not Schur with a margin, CΓ_v conditioning).
struct OptimalGainCost : public ceres::FirstOrderFunction {
  OptimalGainCost(const LinearSystem& sys, double h, const DiscreteGainSpec& spec, const Matrix& R_w)
      : sys_d(zohDiscretize(sys, h)), h(h), W0(spec.W0), weight(spec.weight), R_w(R_w) {
    if (spec.sample_jitter > 0.0)  // the ends of the certified interval: Φ there
      for (double f : {1.0 - spec.sample_jitter, 1.0 + spec.sample_jitter}) Phi_ends.push_back(zohDiscretize(sys, f * h).A);
  }
  long np() const { return sys_d.n() * sys_d.p(); }
  bool value(const double* theta, double* J) const {
    try {
      const Matrix Y = Eigen::Map<const Matrix>(theta, sys_d.n(), sys_d.p());
      const Matrix K = Eigen::Map<const Matrix>(theta + np(), sys_d.n(), sys_d.p());
      const CuioDesign d = cuioMatrices(sys_d, Y, uioE(sys_d, Y), K);
      if (!(spectralRadius(d.N) < 1.0 - 1e-6)) return false;
      for (const Matrix& Phi : Phi_ends)  // N(h) = MΦ(h) - KC at the jitter's ends
        if (!(spectralRadius(d.M * Phi - K * sys_d.C) < 1.0 - 1e-6)) return false;
      *J = h * solveDiscreteLyapunov(d.N, 0.5 * (W0 + W0.transpose()), "transient X").X.trace();
      if (weight > 0.0 && R_w.size()) *J += weight * discreteErrorCovariance(d, sys_d.C, R_w).trace();
      return std::isfinite(*J);
    } catch (const Error&) {
      return false;
    }
  }
  bool Evaluate(const double* theta, double* cost, double* gradient) const override {
    if (!value(theta, cost)) return false;
    if (!gradient) return true;
    std::vector<double> t(theta, theta + NumParameters());
    for (int i = 0; i < NumParameters(); ++i) {
      const double step = 1e-6 * std::max(1.0, std::abs(t[i])), keep = t[i];
      double jp = 0.0, jm = 0.0;
      t[i] = keep + step;
      const bool up = value(t.data(), &jp);
      t[i] = keep - step;
      const bool down = value(t.data(), &jm);
      t[i] = keep;
      if (!up || !down) return false;
      gradient[i] = (jp - jm) / (2.0 * step);
    }
    return true;
  }
  int NumParameters() const override { return static_cast<int>(2 * np()); }

  LinearSystem sys_d;
  double h;
  Matrix W0;
  double weight;
  Matrix R_w;
  std::vector<Matrix> Phi_ends;
};

// (Y, K) of least J from one start (a design of the given spec); false if the start has none.
bool descendOptimal(const LinearSystem& sys, double h, const Matrix& Y_start, const DiscreteGainSpec& start_spec,
                    const OptimalGainCost& cost, Matrix* Y_best, Matrix* K_best, double* J_best);
void optimalGain(const LinearSystem& sys, double h, const Matrix& Y_given, const DiscreteGainSpec& gain,
                 Matrix* Y, Matrix* K);

}  // namespace

Matrix minVarianceY(const LinearSystem& sys, double h, const Matrix& Y_start, const Vector& noise_sigma) {
  const LinearSystem sys_d = zohDiscretize(sys, h);
  requireShape(Y_start, sys.n(), sys.p(), "Y");
  requireFinite(Y_start, "Y");
  const Matrix noise = noiseCovariance(noise_sigma, sys.p(), "uio/gain/noise_sigma");
  Matrix best = Y_start;
  double best_trace = std::numeric_limits<double>::infinity();
  const bool from_start = descendY(sys_d, noise, Y_start, &best, &best_trace);
  const bool from_zero = descendY(sys_d, noise, Matrix::Zero(sys.n(), sys.p()), &best, &best_trace);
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
  Matrix Y = choose_Y ? minVarianceY(sys, h, Y_given, gain.noise_sigma) : Y_given;
  Matrix K_optimal;
  if (gain.method == DiscreteGainSpec::Method::kOptimal) optimalGain(sys, h, Y_given, gain, &Y, &K_optimal);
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
    case DiscreteGainSpec::Method::kOptimal:
      K = K_optimal;
      break;
  }
  CuioDesign d = discreteCuioFromGain(sys_d, Y, E, K);
  verifyCuioIdentities(sys_d, d);  // MΓ_v = 0, LC - MΦ + NM = 0 on the sampled plant
  d.warnings = warnings;
  return d;
}

namespace {

bool descendOptimal(const LinearSystem& sys, double h, const Matrix& Y_start, const DiscreteGainSpec& start_spec,
                    const OptimalGainCost& cost, Matrix* Y_best, Matrix* K_best, double* J_best) {
  std::vector<double> theta(static_cast<size_t>(cost.NumParameters()));
  try {
    const CuioDesign d = designDiscreteCuio(sys, h, Y_start, start_spec);
    Eigen::Map<Matrix>(theta.data(), sys.n(), sys.p()) = d.Y;
    Eigen::Map<Matrix>(theta.data() + cost.np(), sys.n(), sys.p()) = d.K;
  } catch (const Error&) {
    return false;
  }
  double start = 0.0;
  if (!cost.value(theta.data(), &start)) return false;
  const std::vector<double> theta0 = theta;
  const ceres::GradientProblemSolver::Summary summary = minimise(new OptimalGainCost(cost), theta.data(), 300);
  double J = start;
  if (!summary.IsSolutionUsable() || !cost.value(theta.data(), &J) || J > start) {
    J = start;  // never worse than the start
    theta = theta0;
  }
  if (J >= *J_best) return true;
  *J_best = J;
  *Y_best = Eigen::Map<const Matrix>(theta.data(), sys.n(), sys.p());
  *K_best = Eigen::Map<const Matrix>(theta.data() + cost.np(), sys.n(), sys.p());
  return true;
}

// (Opt-gain_d) from the minimum-variance start (with noise) and the deadbeat one.
void optimalGain(const LinearSystem& sys, double h, const Matrix& Y_given, const DiscreteGainSpec& spec,
                 Matrix* Y, Matrix* K) {
  const int n = sys.n(), p = sys.p();
  DiscreteGainSpec gain = spec;
  if (gain.W0.size() == 0 && gain.initial_lower.size())  // the plant file's box of x(0)
    gain.W0 = initialErrorMomentUniformBox(gain.x_hat0.size() ? gain.x_hat0 : Vector::Zero(n), gain.initial_lower,
                                           gain.initial_upper);
  requireShape(gain.W0, n, n, "uio/gain/W0");
  requireFinite(gain.W0, "uio/gain/W0");
  if (!(gain.weight >= 0.0) || !std::isfinite(gain.weight))
    throw Error(ErrorKind::kConfig, "uio/gain/weight", "must be finite and >= 0");
  const bool noisy = gain.noise_sigma.size() > 0 && gain.noise_sigma.maxCoeff() > 0.0;
  const Matrix R_w = noisy ? noiseCovariance(gain.noise_sigma, p, "uio/gain/noise_sigma") : Matrix();
  const OptimalGainCost cost(sys, h, gain, R_w);
  double J = std::numeric_limits<double>::infinity();
  bool any = false;
  if (noisy) {
    DiscreteGainSpec mv = gain;
    mv.method = DiscreteGainSpec::Method::kMinVariance;
    any |= descendOptimal(sys, h, Y_given, mv, cost, Y, K, &J);
  }
  DiscreteGainSpec db;
  db.method = DiscreteGainSpec::Method::kDeadbeat;
  any |= descendOptimal(sys, h, Y_given, db, cost, Y, K, &J);
  any |= descendOptimal(sys, h, Matrix::Zero(n, p), db, cost, Y, K, &J);
  if (!any)
    throw Error(ErrorKind::kSolver, "uio/gain",
                "method optimal found no start: neither the minimum-variance nor the deadbeat design exists here");
}

}  // namespace

CuioDesign discreteCuioAt(const LinearSystem& sys, const CuioDesign& d, double h) {
  const LinearSystem sys_h = zohDiscretize(sys, h);
  CuioDesign out = discreteCuioFromGain(sys_h, d.Y, d.E, d.K);
  const double md = (out.M * sys_h.D).norm() / std::max(1e-300, out.M.norm() * sys_h.D.norm());
  if (md > kCuioIdentityTolerance)
    out.warnings.push_back("at h = " + formatShort(h) + " s, |M Gamma_v(h)|/(|M||Gamma_v(h)|) = " +
                           formatShort(md) + ": v leaks into the error at this period");
  return out;
}

Theorem1Data discreteTheorem1Data(const LinearSystem& sys, const CuioDesign& d, double h0, double jitter) {
  Theorem1Data data{d.N, d.M, d.E, sys.C};
  data.periods = jitterPeriods(h0, jitter, kJitterLmiInnerPeriods);
  for (double h : data.periods) data.N_samples.push_back(discreteCuioAt(sys, d, h).N);  // N(h) = MΦ(h) - KC
  return data;
}

JitterCertificate jitterCover(const LinearSystem& sys, const CuioDesign& d, double h0, double jitter,
                              const Matrix& P, const Matrix& F, double lambda_f) {
  JitterCertificate c;
  // The remainder is linear in the spacing: halve it while the margin on the periods holds.
  for (int count = kJitterCoverPeriods; count <= kJitterCoverMaxPeriods; count = 2 * count - 1) {
    const std::vector<double> periods = jitterPeriods(h0, jitter, jitter > 0.0 ? count - 2 : 0);
    std::vector<Matrix> N;
    for (double h : periods) N.push_back(discreteCuioAt(sys, d, h).N);  // N(h) = MΦ(h) - KC
    c = jitterCertificateGap(sys.A, d.M, N, periods, P, F, lambda_f);
    c.periods = static_cast<int>(periods.size());
    if (c.covered || !(c.grid_margin > 0.0) || jitter == 0.0) break;
  }
  return c;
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
