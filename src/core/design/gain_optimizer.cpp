#include "reset_uio/core/design/gain_optimizer.h"

#include <ceres/ceres.h>

#include <cmath>
#include <limits>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/model/initial_box.h"
#include "core/numerics/lyapunov.h"

namespace reset_uio {

Matrix initialErrorMomentUniformBox(const Vector& x_hat0, const Vector& lower,
                                    const Vector& upper) {
  requireFinite(x_hat0, "x_hat0");
  InitialBox{lower, upper}.validate(x_hat0.size(), "initial_state_box");
  const Vector m = x_hat0 - 0.5 * (lower + upper);             // E[e(0)], e(0) = x̂(0) - x(0)
  const Vector var = (upper - lower).array().square() / 12.0;  // Var of U[l, u]
  return m * m.transpose() + Matrix(var.asDiagonal());         // W₀ = m mᵀ + diag((u-l)²/12)
}

Matrix initialErrorMomentVertices(const Matrix& vertex_errors) {
  if (vertex_errors.rows() < 1 || vertex_errors.cols() < 1)
    throw Error(ErrorKind::kSize, "vertex_errors", "needs at least one vertex (n×N_v, N_v ≥ 1)");
  requireFinite(vertex_errors, "vertex_errors");
  return vertex_errors * vertex_errors.transpose() /
         static_cast<double>(vertex_errors.cols());  // W₀ = (1/N_v) Σ e_vi e_viᵀ
}

Matrix initialErrorMoment(const Vector& x_hat0, const Vector& lower, const Vector& upper,
                          bool vertices) {
  if (lower.size() == 0 || upper.size() == 0)
    throw Error(ErrorKind::kConfig, "uio/gain/initial_state_box",
                "missing: the optimal gain needs the box of x(0) ({lower: [..], upper: [..]})");
  if (!vertices) return initialErrorMomentUniformBox(x_hat0, lower, upper);
  const InitialBox box{lower, upper};
  box.validate(x_hat0.size(), "initial_state_box");
  return initialErrorMomentVertices(box.vertexErrors(x_hat0, "initial_state_box"));
}

GainObjective::GainObjective(const LinearSystem& sys, const Matrix& E, const Matrix& W0,
                             double noise_sigma, double weight)
    : sigma_(noise_sigma), weight_(weight) {
  sys.validate();
  const int n = sys.n(), p = sys.p();
  requireShape(E, n, p, "E");
  requireFinite(E, "E");
  requireShape(W0, n, n, "W0");
  requireFinite(W0, "W0");
  if ((W0 - W0.transpose()).norm() > 1e-10 * std::max(1.0, W0.norm()))
    throw Error(ErrorKind::kConfig, "W0", "must be symmetric (E[e(0) e(0)ᵀ])");
  if (!std::isfinite(noise_sigma) || noise_sigma < 0.0)
    throw Error(ErrorKind::kConfig, "noise_sigma", "must be finite and ≥ 0");
  if (!std::isfinite(weight) || weight < 0.0)
    throw Error(ErrorKind::kConfig, "weight", "must be finite and ≥ 0");
  const Matrix M = Matrix::Identity(n, n) + E * sys.C;  // M = I + EC
  MA_ = M * sys.A;
  C_ = sys.C;
  S_ = Matrix::Identity(p, p) + sys.C * E;               // S = I + CE, L = K S - MAE
  MAE_ = MA_ * E;
  W0_ = 0.5 * (W0 + W0.transpose());
}

bool GainObjective::evaluate(const Matrix& K, GainObjectiveValue* value, bool with_gradient,
                             double hurwitz_margin) const {
  requireShape(K, n(), p(), "K");
  requireFinite(K, "K");
  GainObjectiveValue& v = *value;
  v.N = N(K);
  v.L = L(K);
  v.spectral_abscissa = spectralAbscissa(v.N);
  if (!(v.spectral_abscissa < -hurwitz_margin)) {  // Hurwitz guard: J = +∞ outside
    v.J = v.J0 = v.trace_sigma = std::numeric_limits<double>::infinity();
    return false;
  }
  const double s2 = sigma_ * sigma_;
  try {
    const Matrix I = Matrix::Identity(n(), n());
    v.X = solveLyapunovTransposed(v.N, I, "cost Gramian X").X;      // NᵀX + XN + I = 0
    v.Sigma = s2 > 0.0 ? solveLyapunov(v.N, s2 * v.L * v.L.transpose(), "noise covariance Σ").X
                       : Matrix::Zero(n(), n());                    // NΣ + ΣNᵀ + σ²LLᵀ = 0
    v.J0 = (v.X * W0_).trace();                                     // J₀ = trace(X W₀)
    v.trace_sigma = v.Sigma.trace();
    v.J = v.J0 + weight_ * v.trace_sigma;                           // J = J₀ + w trace Σ
    if (with_gradient) {
      const Matrix P = solveLyapunov(v.N, W0_, "initial-error Gramian P").X;  // NP + PNᵀ + W₀ = 0
      const Matrix Pi = P + weight_ * v.Sigma;                      // NΠ + ΠNᵀ + W = 0
      v.gradient = 2.0 * v.X * (weight_ * s2 * v.L * S_.transpose() - Pi * C_.transpose());
    }
  } catch (const Error& err) {
    if (err.kind() != ErrorKind::kSolver) throw;
    v.J = v.J0 = v.trace_sigma = std::numeric_limits<double>::infinity();
    return false;  // too close to the Hurwitz boundary to solve reliably
  }
  return std::isfinite(v.J);
}

void GainOptimizerOptions::validate() const {
  if (max_iterations < 1) throw Error(ErrorKind::kConfig, "max_iterations", "must be ≥ 1");
  if (!(function_tolerance >= 0.0))
    throw Error(ErrorKind::kConfig, "function_tolerance", "must be ≥ 0");
  if (!(gradient_tolerance >= 0.0))
    throw Error(ErrorKind::kConfig, "gradient_tolerance", "must be ≥ 0");
  if (!(parameter_tolerance >= 0.0))
    throw Error(ErrorKind::kConfig, "parameter_tolerance", "must be ≥ 0");
  if (lbfgs_rank < 1) throw Error(ErrorKind::kConfig, "lbfgs_rank", "must be ≥ 1");
  if (!(hurwitz_margin >= 0.0) || !std::isfinite(hurwitz_margin))
    throw Error(ErrorKind::kConfig, "hurwitz_margin", "must be finite and ≥ 0");
}

namespace {

// J(K) for Ceres over K = K_start + Θ Uᵀ (Θ n×r, column-major): U (p×r, orthonormal) spans
// the output combinations the optimizer may change (all of ℝᵖ, or range(S)).
class GainCost : public ceres::FirstOrderFunction {
 public:
  GainCost(const GainObjective& objective, const Matrix& K_start, const Matrix& U,
           double margin, GainOptimization* stats)
      : objective_(objective), K_start_(K_start), U_(U), margin_(margin), stats_(stats) {}

  Matrix gain(const double* theta) const {
    return K_start_ + Eigen::Map<const Matrix>(theta, objective_.n(), U_.cols()) * U_.transpose();
  }

  bool Evaluate(const double* parameters, double* cost, double* gradient) const override {
    const Matrix K = gain(parameters);
    ++stats_->evaluations;
    if (!K.allFinite()) {
      ++stats_->rejected_evaluations;
      return false;
    }
    GainObjectiveValue v;
    if (!objective_.evaluate(K, &v, gradient != nullptr, margin_)) {
      ++stats_->rejected_evaluations;  // the step left the Hurwitz set: Ceres shortens it
      return false;
    }
    *cost = v.J;
    if (gradient)  // ∂J/∂Θ = (∂J/∂K) U
      Eigen::Map<Matrix>(gradient, objective_.n(), U_.cols()) = v.gradient * U_;
    return true;
  }

  int NumParameters() const override { return objective_.n() * static_cast<int>(U_.cols()); }

 private:
  const GainObjective& objective_;
  Matrix K_start_, U_;
  double margin_;
  GainOptimization* stats_;
};

// Records max Re λ(N) of every accepted iterate (the state is updated every iteration).
class AbscissaRecorder : public ceres::IterationCallback {
 public:
  AbscissaRecorder(const GainObjective& objective, const GainCost& cost, const double* theta,
                   std::vector<double>* out)
      : objective_(objective), cost_(cost), theta_(theta), out_(out) {}

  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    out_->push_back(spectralAbscissa(objective_.N(cost_.gain(theta_))));
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const GainObjective& objective_;
  const GainCost& cost_;
  const double* theta_;
  std::vector<double>* out_;
};

}  // namespace

GainOptimization optimizeObserverGain(const GainObjective& objective, const Matrix& K_start,
                                      const GainOptimizerOptions& options) {
  options.validate();
  GainOptimization result;
  result.K_start = K_start;
  if (!objective.evaluate(K_start, &result.start, true, options.hurwitz_margin))
    throw Error(ErrorKind::kNotHurwitz, "K",
                "the start gain does not make N = MA - KC Hurwitz with margin " +
                    std::to_string(options.hurwitz_margin) + " (max Re λ = " +
                    std::to_string(result.start.spectral_abscissa) + "): start from the LQR gain");
  // U: orthonormal basis of the output combinations K may act on (UIO-Cond: S CD = 0).
  const Eigen::JacobiSVD<Matrix> svd(objective.S(), Eigen::ComputeFullU);
  const int rank_s = numericalRank(objective.S());
  const Matrix U = options.hold_noise_free_gain
                       ? Matrix(svd.matrixU().leftCols(rank_s))      // range(S)
                       : Matrix(Matrix::Identity(objective.p(), objective.p()));
  result.optimized_dimensions = objective.n() * static_cast<int>(U.cols());
  result.held_dimensions = objective.n() * objective.p() - result.optimized_dimensions;
  result.bounded = objective.weight() * objective.noiseSigma() * objective.noiseSigma() > 0.0 &&
                   (options.hold_noise_free_gain || rank_s == objective.p());
  result.K = K_start;
  result.optimum = result.start;
  if (result.optimized_dimensions == 0) {
    result.converged = true;
    result.report = "nothing to optimise: S = I + CE = 0, L does not depend on K";
    return result;
  }

  Vector theta = Vector::Zero(result.optimized_dimensions);  // Θ = 0: K = K_start
  auto* cost = new GainCost(objective, K_start, U, options.hurwitz_margin, &result);
  ceres::GradientProblem problem(cost);  // the problem owns the cost
  ceres::GradientProblemSolver::Options solver_options;
  solver_options.line_search_direction_type = ceres::LBFGS;
  solver_options.max_lbfgs_rank = options.lbfgs_rank;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.gradient_tolerance = options.gradient_tolerance;
  solver_options.parameter_tolerance = options.parameter_tolerance;
  solver_options.minimizer_progress_to_stdout = options.verbose;
  solver_options.logging_type = options.verbose ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  solver_options.update_state_every_iteration = true;
  AbscissaRecorder recorder(objective, *cost, theta.data(), &result.iterate_abscissa);
  solver_options.callbacks.push_back(&recorder);

  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(solver_options, problem, theta.data(), &summary);
  result.report = summary.BriefReport();
  result.iterations = static_cast<int>(summary.iterations.size());
  result.converged = summary.termination_type == ceres::CONVERGENCE;
  if (!summary.IsSolutionUsable())
    throw Error(ErrorKind::kSolver, "gain optimizer", "Ceres failed: " + summary.message);

  const Matrix K = cost->gain(theta.data());
  GainObjectiveValue optimum;
  if (objective.evaluate(K, &optimum, true, options.hurwitz_margin) &&
      optimum.J <= result.start.J) {  // never hand back a worse gain than the start
    result.K = K;
    result.optimum = optimum;
  }
  return result;
}

GainOptimization optimalGainFromLqr(const LinearSystem& sys, const CuioDesign& lqr, const Matrix& W0,
                                    double noise_sigma, double weight, const GainOptimizerOptions& options) {
  const GainObjective objective(sys, lqr.E, W0, noise_sigma, weight);
  return optimizeObserverGain(objective, lqr.K, options);
}

}  // namespace reset_uio
