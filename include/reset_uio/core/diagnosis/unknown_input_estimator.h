#pragma once
// The unknown input v reconstructed from the state estimate (v̂). Over one
// sample interval [t_{k-1}, t_k] with u and v held (ZOH, as SampledPlant discretises):
//   x_k = Φ x_{k-1} + Γ_u u_{k-1} + Γ_v v_{k-1},   [Γ_u Γ_v] = ∫₀ʰ e^{Aσ} dσ [B D],  Φ = e^{Ah},
// so with x̂ in place of x
//   v̂_{k-1} = Γ_v⁺ (x̂_k - Φ x̂_{k-1} - Γ_u u_{k-1}),                         (1)
// known at t_k for the interval that ends there. With e = x̂ - x the error of (1) is exactly
//   v̂_{k-1} - v_{k-1} = Γ_v⁺ (e_k - Φ e_{k-1}):                               (2)
// exact (to rounding) when the estimate is; on the sampled path the linear-y flow leaves an
// intersample error in e and (2) is its size (doc/fdi.md has the numbers).
// Γ_v ≈ h D for small h, so (CD full column rank ⇒ D full column rank) Γ_v has full column
// rank, but not for every h (e^{Aσ} can rotate D out of itself: an oscillator at h = 2π/ω
// has Γ_v = 0). The rank is checked per period against the size Γ_v has without rank loss,
// σ_max(D) · min(h, 1/‖A‖_F) (h D for short steps, A⁻¹ D for long ones, A stable):
// σ_min(Γ_v) ≤ kUnknownInputRankTolerance times it means no v̂ (valid() false, the reason
// says so). The ratio, not σ_min/σ_max alone: with m = 1 that is 1 whatever Γ_v is.
// Noise on y enters x̂ = Z - E y directly, and (1) differences it over one step: a noise of
// order ‖Γ_v⁺ E‖ σ ≈ ‖D⁺E‖ σ / h. The optional first-order low-pass (time constant τ =
// `unknown_input_filter` seconds, 0 = off) is discretised exactly for the step with the raw
// v̂ held over it: v̄_k = α v̄_{k-1} + (1 - α) v̂_{k-1}, α = e^{-h/τ}; it starts at the first
// raw value after a restart.
// (1) needs x̂ to flow over the interval: where the R-UIO jumped, x̂ jumps and (1) does not
// hold, so the interval is skipped and v̂ held (status kHeldJump). The per-sample path never
// throws: a bad dt, size or NaN skips the interval with a reason and leaves v̂ as it was.
#include <string>

#include "reset_uio/core/numerics/discretization.h"
#include "reset_uio/core/observer/observer_config.h"
#include "reset_uio/core/runtime/sampled_estimator.h"

namespace reset_uio {

// σ_min(Γ_v) / (σ_max(D) min(h, 1/‖A‖)) at or below it: Γ_v has lost column rank (Γ_v⁺ would
// amplify the error of x̂ 1e8 times more than at a short step).
constexpr double kUnknownInputRankTolerance = 1e-8;

enum class UnknownInputStatus {
  kNone,           // nothing since the (re)start: no previous x̂ yet
  kUpdated,        // v̂ from this interval, (1)
  kHeldJump,       // the R-UIO jumped inside the interval: v̂ held
  kHeldBadInput,   // dt, a size or a non-finite value: interval skipped, v̂ held
  kRankDeficient   // Γ_v has lost column rank at this period: no v̂ (valid() false)
};
const char* toString(UnknownInputStatus status);  // snake_case: "updated", "held_jump", ...

class UnknownInputEstimator {
 public:
  // Needs only config.plant (validated, Error naming the matrix); Error(kConfig,
  // "unknown_input_filter") unless filter_time_constant is finite and ≥ 0.
  explicit UnknownInputEstimator(const ObserverConfig& config, double filter_time_constant = 0.0);

  // One interval of dt seconds: x̂ at its ends, u held over it (empty = 0 when B = 0 or
  // q = 0), `jumped` whether x̂ jumped inside it. Returns whether v̂ was updated.
  bool update(double dt, const Vector& x_hat_prev, const Vector& x_hat, const Vector& u_prev, bool jumped);
  // The same from SampledEstimator's result, keeping x̂_{k-1} itself: kInitialized
  // restarts, kRejected changes nothing, kFlowed / kReset (jumped) update; x_hat =
  // estimate() (or baselineEstimate()) after process(), u = the Sample's u.
  bool observe(const EstimatorStep& step, const Vector& x_hat, const Vector& u);
  void restart();  // a new run: no previous x̂, no v̂, the filter empty

  const Vector& estimate() const { return filtered_; }  // v̂ (filtered when τ > 0), units of v
  const Vector& raw() const { return raw_; }            // (1) of the last updated interval
  bool valid() const { return valid_; }                 // a v̂ exists and Γ_v had full rank
  UnknownInputStatus status() const { return status_; }
  const std::string& reason() const { return reason_; }  // why the last interval was skipped
  double filterTimeConstant() const { return tau_; }
  // σ_min(Γ_v) / (σ_max(D) min(h, 1/‖A‖)) at the last period seen (0 before the first interval).
  double rankRatio() const { return rank_ratio_; }
  int m() const { return static_cast<int>(plant_.D.cols()); }

 private:
  bool skip(UnknownInputStatus status, std::string reason);  // v̂ held; returns false
  bool pseudoInverse(double dt);  // Γ_v⁺ for dt (cached per period); false if rank lost
  void publish(double dt, const Vector& raw);  // raw v̂ and the filter step

  LinearSystem plant_;
  double tau_;
  CachedDiscretizer flow_;      // of (A, [B D]): Φ, [Γ_u Γ_v]
  double pinv_h_ = -1.0;        // the period of gamma_v_pinv_ (-1: none)
  bool pinv_ok_ = false;
  Matrix gamma_v_pinv_;
  double rank_ratio_ = 0.0;
  double d_norm_ = 0.0;         // σ_max(D)
  Vector raw_, filtered_, x_hat_prev_;
  bool valid_ = false, has_prev_ = false;
  UnknownInputStatus status_ = UnknownInputStatus::kNone;
  std::string reason_;
};

}  // namespace reset_uio
