#pragma once
// Conventional UIO (C-UIO), (C-Obs) with the parameters of (UIO-Cond):
//   Z' = N Z + G u + L y,  x̂ = Z - E y,
//   E = -D (CD)⁺ + Y (I - CD (CD)⁺),  M = I + E C (so M D = 0),
//   N = M A - K C,  G = M B,  L = K (I + C E) - M A E.
// The error e = x̂ - x obeys e' = N e and e = Z - M x at all times.
#include <string>
#include <vector>

#include "reset_uio/core/model/cuio_design.h"
#include "reset_uio/core/model/linear_system.h"
#include "reset_uio/core/observer/observer_config.h"

namespace reset_uio {

struct GainSpec {
  enum class Method { kLqr, kGiven, kOptimal };
  Method method = Method::kLqr;
  Matrix Q, R;   // LQR weights on the dual problem (empty = identity)
  Matrix K;      // method kGiven
  double weight = 1.0;        // kOptimal: weight of the noise term (see gain_optimizer.h)
  double noise_sigma = 0.0;   // kOptimal: σ of white measurement noise on y (uio/gain/noise_sigma,
                              // else the plant file's top-level noise_sigma)
  // kOptimal: the known set of x(0) that W₀ = E[e(0)e(0)ᵀ] averages over (gain_optimizer.h);
  // the box and x̂(0) are read for any method (`ruio_design gain` compares the gains on them).
  Vector initial_lower, initial_upper;  // box of x(0); lower_i = upper_i pins x_i
  Vector x_hat0;                        // the observer's x̂(0) (empty = 0)
  bool initial_vertices = false;        // W₀ over the box corners, not uniform on the box
};

// The gain of a discrete design (discrete_uio_design.h says what each method computes).
struct DiscreteGainSpec {
  enum class Method { kLqr, kMinVariance, kDeadbeat, kOptimal, kGiven };
  Method method = Method::kMinVariance;
  Matrix Q, R;          // kLqr weights of the dual DARE (empty = identity)
  Matrix K;             // kGiven
  Vector noise_sigma;   // kMinVariance: σ_j of w per output (size p), or size 1 = all outputs
  bool choose_Y = true; // kMinVariance: Y chosen with K (minVarianceY); false: the given Y
  // kOptimal: W₀ = E[e(0)e(0)ᵀ] of the known start (n×n) and the weight w (seconds) of the
  // steady variance against the transient, J(Y, K) = h·trace Stein(N, W₀) + w·trace cov(e).
  Matrix W0;             // empty: the uniform moment of the box below about x_hat0 (default 0)
  Vector initial_lower, initial_upper, x_hat0;  // uio/gain/initial_state_box, uio/gain/x_hat0
  double weight = 1.0;
  double sample_jitter = 0.0;  // kOptimal: N(h) Schur also at h(1 ± jitter) (a fast N is fragile)
};

// The plant file's design input, typed (parsePlantConfig, config_io.h): the plant and its
// uio: section. uio/domain: discrete asks for the discrete UIO of the plant sampled at
// uio/sample_rate (Hz), certified for periods within ± uio/sample_jitter (relative), with
// uio/gain read as a DiscreteGainSpec (methods lqr, min_variance, deadbeat, given).
struct PlantConfig {
  LinearSystem sys;
  Matrix Y;
  GainSpec gain;
  DesignDomain domain = DesignDomain::kContinuous;
  double sample_rate = 0.0, sample_jitter = 0.0;
  DiscreteGainSpec discrete_gain;
  double period() const { return sample_rate > 0.0 ? 1.0 / sample_rate : 0.0; }
};

// Conditioning limits of CD, whose pseudo-inverse builds E: above kCdWarnCondition the
// design warns (E, M lose about log10(cond) digits), above kCdMaxCondition it is refused.
constexpr double kCdWarnCondition = 1e8;
constexpr double kCdMaxCondition = 1e12;
// The C-UIO identities MD = 0 and LC - MA + NM = 0 (e = Z - Mx obeys e' = Ne) must hold
// to this relative accuracy after the design, or it is refused.
constexpr double kCuioIdentityTolerance = 1e-8;

// 2-norm condition number σ_max/σ_min of CD (its m singular values); +inf if σ_min = 0.
double conditionCD(const LinearSystem& sys);

// Relative residuals of the C-UIO identities:
//   md = |MD|_F / (|M|_F |D|_F),  lc = |LC - MA + NM|_F / (|L|_F|C|_F + |M|_F|A|_F + |N|_F|M|_F).
struct CuioResiduals {
  double md = 0.0, lc = 0.0;
};
CuioResiduals cuioResiduals(const LinearSystem& sys, const CuioDesign& d);

// Throws Error(kRank, "M*D") or Error(kSolver, "L*C - M*A + N*M") naming the residual
// when it exceeds kCuioIdentityTolerance.
void verifyCuioIdentities(const LinearSystem& sys, const CuioDesign& d);

// E from (UIO-Cond); checks D full column rank, rank(CD) = rank(D) and
// cond(CD) <= kCdMaxCondition (Error kRank, field "C*D", with the number).
Matrix uioE(const LinearSystem& sys, const Matrix& Y);

// LQR on the dual: X solves the CARE for ((MA)ᵀ, Cᵀ, Q, R), K = X Cᵀ R⁻¹.
Matrix lqrObserverGain(const Matrix& MA, const Matrix& C, const Matrix& Q, const Matrix& R);

// (UIO-Cond)'s M, N, G, L for a given K, unchecked: also the discrete C-UIO's on the sampled
// plant (A, B) = (Φ, Γ_u), discrete_uio_design.h. Error(kSize/kNonFinite, "K").
CuioDesign cuioMatrices(const LinearSystem& sys, const Matrix& Y, const Matrix& E, const Matrix& K);

// Completes (UIO-Cond) for a given K: N, G, L. Throws kNotHurwitz if N is not Hurwitz.
CuioDesign cuioFromGain(const LinearSystem& sys, const Matrix& Y, const Matrix& E,
                        const Matrix& K);

// The C-UIO with the LQR gain of the spec's Q, R (identity when empty; its method is not
// looked at): the start of the optimal gain (optimalGainFromLqr, gain_optimizer.h).
CuioDesign lqrCuio(const LinearSystem& sys, const Matrix& Y, const GainSpec& weights);

// Full design: validate, E and M, detectability of (C, MA), K by the spec, N Hurwitz,
// then verifyCuioIdentities. cond(CD) > kCdWarnCondition lands in warnings.
// Method kOptimal starts from LQR and needs gain_optimizer (designCuio handles it there).
CuioDesign designCuio(const LinearSystem& sys, const Matrix& Y, const GainSpec& gain);

}  // namespace reset_uio
