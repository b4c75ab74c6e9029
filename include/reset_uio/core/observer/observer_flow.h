#pragma once
// The observer's map over one sample period h, in the domain its design was made for:
//   continuous (C-Obs):  Z' = N Z + G u + L y, exact for u held and y linear over the step
//     (discretization.h): Z⁺ = e^{Nh} Z + Γ₀ w(0) + Γ₁ (w(h) - w(0)), w = [u; y];
//   discrete (C-Obs_d):  z_{k+1} = N(h) z_k + G(h) u_k + L(h) y_k, with the design's E, M, K
//     and the plant sampled exactly at the actual period (zero-order hold),
//       N(h) = M Φ(h) - K C,  G(h) = M Γ_u(h),  L(h) = K (I + C E) - M Φ(h) E,
//     Φ(h) = e^{Ah}, Γ_u(h) = ∫₀ʰ e^{As} ds B; at the design's period h₀ these are its N, G, L
//     (sample-time jitter changes Φ, not the structure: M Γ_v(h) = O(h |h - h₀|), doc/design.md).
// Both give one DiscreteStep {Φ, Γ₀, Γ₁} so that the observer, the vertex trajectories and
// the noise model apply them the same way: discrete has Γ₁ = 0 (z_{k+1} uses y_k only).
#include "reset_uio/core/numerics/discretization.h"
#include "reset_uio/core/observer/observer_config.h"

namespace reset_uio {

// What the map carries besides Z: nothing (the error e' = N e), y (the noise model's (N, L))
// or [u; y] (the observer).
enum class FlowInputs { kNone, kOutput, kInputAndOutput };

class ObserverFlow {
 public:
  ObserverFlow() = default;
  // The flow of `config`'s design (its domain) with the inputs asked for.
  ObserverFlow(const ObserverConfig& config, FlowInputs inputs);
  // A continuous flow of Z' = N Z + B w (no design needed: the paper's examples, tests).
  static ObserverFlow continuous(const Matrix& N, const Matrix& B);

  const DiscreteStep& step(double h);  // recomputed only when h changes (relative 1e-12)
  bool discrete() const { return discrete_; }
  const Matrix& N() const { return N_; }  // the generator (continuous) or N(h₀) (discrete)

 private:
  bool discrete_ = false;
  FlowInputs inputs_ = FlowInputs::kNone;
  Matrix N_;
  CachedDiscretizer continuous_;  // of (N, B) (continuous), of the plant (A, B) (discrete)
  Matrix M_, E_, KJ_, KC_;        // discrete: M, E, K (I + C E), K C
  DiscreteStep cached_;
  bool valid_ = false;
};

}  // namespace reset_uio
