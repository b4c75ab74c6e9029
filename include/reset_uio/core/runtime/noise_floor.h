#pragma once
// The reset floor of noise-aware supervision: with white noise of std σ on each output y,
// the C-UIO error settles at the stationary covariance Σ of
//     N Σ + Σ Nᵀ + σ² L Lᵀ = 0        (e' = N e + L n, the C-UIO's noise input)
// and E[eᵀPe] = trace(P Σ). Resets below V_floor = κ · trace(P Σ) only feed noise into x̂,
// so VertexSupervisor allows a reset only while max_i V_i > V_floor (SupervisorOptions::v_floor).
// σ is taken as the intensity of continuous white noise (as in the `gain` objective, §2.7);
// sampled noise of std σ at f Hz has intensity σ²/f, which κ absorbs (chosen at 100 Hz).
// A discrete design has the sampled error's own Σ = σ² Σ₁ at its period h₀ (sampled_noise.h):
// V_floor = κ E[eᵀPe] at stationarity.
#include "reset_uio/core/observer/observer_config.h"

namespace reset_uio {

// κ of the auto floor; measured on the paper example at 100 Hz (scripts/noise_study.sh).
constexpr double kDefaultResetFloorKappa = 1.0;

// Σ of N Σ + Σ Nᵀ + σ² L Lᵀ = 0 (zero for σ = 0). Error(kConfig, "noise_sigma") if σ < 0
// or not finite; the Lyapunov solver's errors otherwise.
Matrix stationaryErrorCovariance(const Matrix& N, const Matrix& L, double noise_sigma);

// κ · trace(P Σ) with the config's N, L and P (discrete: Σ = σ² Σ₁(h₀)); 0 for σ = 0. Error naming noise_sigma or
// reset_floor_kappa (κ must be finite and > 0).
double autoResetFloor(const ObserverConfig& config, double noise_sigma, double kappa);

}  // namespace reset_uio
