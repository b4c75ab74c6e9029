#pragma once
// Optimal C-UIO gain K: the gain that minimises the expected estimation-error
// energy over the user's initial set, plus a measurement-noise penalty that keeps K bounded.
// For N(K) = MA - KC Hurwitz and L(K) = K S - MAE, S = I + CE (UIO-Cond):
//   J₀(K) = E ∫₀^∞ eᵀe dt = trace(X W₀),          NᵀX + XN + I = 0,   W₀ = E[e(0)e(0)ᵀ]
//   trace Σ(K) = σ² trace(Lᵀ X L),                 NΣ + ΣNᵀ + σ² L Lᵀ = 0
//   J(K) = J₀(K) + w · trace Σ(K) = trace(X W),    W = W₀ + w σ² L Lᵀ
// Noise model: white noise n of intensity σ²I on y. The observer integrates y + n, so the
// flow state error ε = Z - Mx obeys ε' = N ε + L n (its covariance is Σ); the read-out
// x̂ = Z - E(y + n) adds -E n, which does not depend on K and is left out of J.
// Gradient (adjoint form, one more Lyapunov solve): with Π from NΠ + ΠNᵀ + W = 0,
//   ∂J/∂K = 2 X (w σ² L Sᵀ - Π Cᵀ)     (n×p; dN = -dK C, dL = dK S).
// Minimised by Ceres (GradientProblem, LBFGS) from a stabilising start (the LQR gain); a
// trial K with N(K) not Hurwitz is rejected (the cost function returns false).
// Bound on the noise term: J(K*) ≤ J(K_start) gives
//   trace Σ(K*) ≤ trace Σ(K_start) + (J₀(K_start) - J₀(K*)) / w.
#include <string>
#include <vector>

#include "reset_uio/core/model/cuio_design.h"
#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

// e(0) = x̂(0) - x(0), x(0) uniform on the box [lower, upper] (lower_i = upper_i pins x_i):
//   W₀ = m mᵀ + diag((u - l)²/12),   m = x̂(0) - (l + u)/2.   Error(kSize/kConfig) naming
// "x_hat0", "initial_state_box/lower", "initial_state_box/upper".
Matrix initialErrorMomentUniformBox(const Vector& x_hat0, const Vector& lower,
                                    const Vector& upper);

// Equal weights on the vertex errors (columns of an n×N_v matrix, e.g. initialVertexErrors):
//   W₀ = (1/N_v) Σᵢ e_vi e_viᵀ.
Matrix initialErrorMomentVertices(const Matrix& vertex_errors);

// W₀ of the box [lower, upper] with x̂(0) = x_hat0: uniform (above), or over the box corners
// (vertices = true; e_vi(0) = x̂(0) - v_i, duplicates dropped as in initialVertexErrors).
Matrix initialErrorMoment(const Vector& x_hat0, const Vector& lower, const Vector& upper,
                          bool vertices);

struct GainObjectiveValue {
  double J0 = 0.0;           // trace(X W₀): expected ∫ eᵀe of the noise-free C-UIO
  double trace_sigma = 0.0;  // trace Σ: steady-state noise-driven error variance
  double J = 0.0;            // J₀ + w trace Σ
  double spectral_abscissa = 0.0;  // max Re λ(N)
  Matrix N, L, X, Sigma;     // N(K), L(K), the cost Gramian X, the noise covariance Σ
  Matrix gradient;           // ∂J/∂K (n×p) when requested
};

// J(K) and its adjoint gradient for one plant, E, W₀, σ and w.
class GainObjective {
 public:
  // E from uioE(sys, Y); W₀ n×n symmetric ≥ 0; noise_sigma ≥ 0; weight ≥ 0.
  // Throws Error(kSize / kNonFinite / kConfig) naming "E", "W0", "noise_sigma", "weight".
  GainObjective(const LinearSystem& sys, const Matrix& E, const Matrix& W0, double noise_sigma,
                double weight);

  // Returns false (value->J = +∞) when N(K) is not Hurwitz with margin `hurwitz_margin`
  // (max Re λ(N) ≥ -margin) or its Lyapunov equations are too ill-conditioned to solve.
  // Throws Error(kSize / kNonFinite) for a K of the wrong shape.
  bool evaluate(const Matrix& K, GainObjectiveValue* value, bool with_gradient = true,
                double hurwitz_margin = 0.0) const;

  Matrix N(const Matrix& K) const { return MA_ - K * C_; }     // N = MA - KC
  Matrix L(const Matrix& K) const { return K * S_ - MAE_; }    // L = K(I + CE) - MAE
  int n() const { return static_cast<int>(MA_.rows()); }
  int p() const { return static_cast<int>(C_.rows()); }
  double noiseSigma() const { return sigma_; }
  double weight() const { return weight_; }
  const Matrix& W0() const { return W0_; }
  const Matrix& S() const { return S_; }  // S = I + CE (p×p), L = K S - MAE

 private:
  Matrix MA_, C_, S_, MAE_, W0_;
  double sigma_, weight_;
};

struct GainOptimizerOptions {
  int max_iterations = 2000;
  double function_tolerance = 1e-12;   // Ceres: |ΔJ| / J
  double gradient_tolerance = 1e-9;    // Ceres: max |∂J/∂K_ij|
  double parameter_tolerance = 1e-12;  // Ceres: |ΔK| / |K|
  int lbfgs_rank = 20;
  double hurwitz_margin = 1e-6;        // reject K with max Re λ(N) ≥ -margin
  bool verbose = false;                // Ceres progress to stdout
  // Gains K → K + a bᵀ with bᵀS = 0 leave L(K) unchanged (such b exist whenever m ≥ 1, as
  // S CD = CMD = 0): the noise term does not penalise them, and J₀ keeps falling along them
  // (they drive the exactly known error component bᵀCε = bᵀCZ, bᵀCM = 0, ever faster to 0).
  // true: K = K_start + Θ Uᵀ, U an orthonormal basis of range(S): those components of K stay
  // at their start value and every direction left changes L. false: all n·p entries free.
  bool hold_noise_free_gain = true;
  void validate() const;               // Error(kConfig) naming the option
};

struct GainOptimization {
  Matrix K_start, K;
  GainObjectiveValue start, optimum;
  int iterations = 0;
  int evaluations = 0;
  int rejected_evaluations = 0;        // trial gains refused by the Hurwitz guard
  std::vector<double> iterate_abscissa;  // max Re λ(N) of every accepted iterate
  bool converged = false;              // Ceres CONVERGENCE (not iteration limit)
  int optimized_dimensions = 0;        // n·rank(S) (held) or n·p (free)
  int held_dimensions = 0;             // n·p - optimized_dimensions
  bool bounded = true;                 // false when w σ² = 0 or noise-free directions free
  std::string report;                  // Ceres BriefReport()
};

// Minimises J from K_start (n×p, N(K_start) Hurwitz; else Error(kNotHurwitz, "K")) over
// K = K_start + Θ Uᵀ (see hold_noise_free_gain).
// Throws Error(kSolver, "gain optimizer") if Ceres fails outright.
GainOptimization optimizeObserverGain(const GainObjective& objective, const Matrix& K_start,
                                      const GainOptimizerOptions& options = {});

// The optimal gain from the LQR start, as designCuio's method optimal, the design's gain
// candidates (gain_design.h) and `ruio_design gain` all take it: J of (sys, lqr.E, W₀, σ, w)
// minimised from lqr.K, lqr the C-UIO with the LQR gain (lqrCuio, uio_design.h).
GainOptimization optimalGainFromLqr(const LinearSystem& sys, const CuioDesign& lqr, const Matrix& W0,
                                    double noise_sigma, double weight,
                                    const GainOptimizerOptions& options = {});

}  // namespace reset_uio
