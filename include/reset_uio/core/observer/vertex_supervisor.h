#pragma once
// Vertex-trajectory reset supervision (Assumption 1, Theorems 2-3).
// The true error stays in the convex hull of the vertex trajectories e_vi (Theorem 3):
// every vertex flows e_vi' = N e_vi and all jump together, e_vi⁺ = H e_vi.
// Per vertex V_i = e_viᵀ P e_vi and s_i = e_viᵀ F e_vi. The rule (TAU_K, jump_all):
//   τ_k = the first instant ≥ t_{k-1} at which the law's condition holds, one τ_k for all
//   vertices, held while the condition stops holding; a reset at t when the law holds and
//   V_i(t) ≤ (1 - ε) V_i(τ_k) for every vertex i  (Theorem 2, eq. (lyap-trm2)).
//   After a reset τ_{k+1} = t_k if the condition still holds (TauRearm::kImmediate), or only
//   at the next fresh entry, outside → inside (TauRearm::kFreshEntry, against chattering).
// Two optional extra terms of the reset condition (both off by default, the paper's rule):
//   the floor max_i V_i > v_floor (no resets once the vertices are below the noise floor) and
//   t ≥ t_last_reset + min_reset_interval (time regularisation; each reset still satisfies
//   (lyap-trm2), so Theorem 3's argument holds). flowToEvent locates the first allowed instant.
// Use per sample: flow(dt); d = decide(); if (d.reset) jump();  The node (SampledEstimator)
// and the offline simulator use flowToEvent() instead, which locates the reset instant
// inside the step. A discrete design (observer_flow.h) flows e_vi ← N(h) e_vi per sample
// and is supervised at the sample instants only (Theorems 2-3 in discrete time: V_i(k) ≤
// (1 - ε) V_i(τ_k)): flowToEvent then flows the whole sample.
#include <vector>

#include "reset_uio/core/numerics/discretization.h"
#include "reset_uio/core/observer/observer_config.h"
#include "reset_uio/core/observer/observer_flow.h"
#include "reset_uio/core/model/initial_box.h"  // the vertex errors e_vi(0) initialize() takes
#include "reset_uio/core/model/reset_law.h"

namespace reset_uio {

enum class TauRearm { kImmediate, kFreshEntry };

constexpr double kDefaultEpsilon = 0.005;  // ε of (lyap-trm2), the paper's value

struct SupervisorOptions {
  ResetLaw law = ResetLaw::kMax;
  double epsilon = kDefaultEpsilon;  // ε ∈ (0, 1) of (lyap-trm2)
  bool enable_reset = true;
  TauRearm rearm = TauRearm::kImmediate;
  // Noise-aware supervision (0 = the paper's behaviour, both off):
  double v_floor = 0.0;             // reset only while max_i V_i > v_floor (the reset floor)
  double min_reset_interval = 0.0;  // seconds; no reset sooner after the last one (time regularisation)
  void validate() const;    // Error(kConfig, "epsilon"/"law"/"reset_floor"/"min_reset_interval")
};

struct SupervisorDecision {
  LawValue law;        // the law's condition at the current instant
  bool tau_armed = false;
  bool reset = false;  // all of (lyap-trm2) holds: jump now
  bool suppressed_by_floor = false;  // the reset is due but for max_i V_i <= v_floor
};

class VertexSupervisor {
 public:
  VertexSupervisor(const Matrix& N, const Matrix& P, const Matrix& F, const Matrix& H,
                   SupervisorOptions options = {});
  // The design's N (in its domain), P, F and H.
  VertexSupervisor(const ObserverConfig& config, SupervisorOptions options = {});

  // Starts at time t0 with the vertex errors as columns (n×N_v) and no reset yet.
  void initialize(const Matrix& vertex_errors, double t0 = 0.0);
  void flow(double dt);             // e_vi ← e^{N dt} e_vi
  SupervisorDecision decide();      // updates τ_k at the current instant; never jumps
  void jump();                      // e_vi ← H e_vi, k ← k + 1, τ per the re-arm rule
  // Flows at most h seconds, stopping at the first reset instant inside the step (located
  // to `time_tol` by a bracketing root finder, event_location.h); returns the time flowed.
  // Discrete: the whole sample (a reset only at its end).
  // decide() is then due. No heap allocation when no event falls inside the step (laws 1, 2).
  double flowToEvent(double h, double time_tol = 1e-10);

  void setOptions(const SupervisorOptions& options);  // takes effect at the next decide()

  const SupervisorOptions& options() const { return options_; }
  const Matrix& vertices() const { return vertices_; }
  double time() const { return t_; }
  int resetCount() const { return resets_; }
  // Resets that became due (law, lyap-trm2, interval) while max_i V_i <= v_floor: counted
  // once per onset at decide(), since the last initialize().
  int suppressedByFloor() const { return suppressed_by_floor_; }
  double lastResetTime() const { return t_last_reset_; }  // t of the last jump; t0 before it
  bool tauArmed() const { return tau_armed_; }
  double tau() const { return tau_; }
  Vector lyapunov() const;          // V_i = e_viᵀ P e_vi
  Vector sector() const;            // s_i = e_viᵀ F e_vi
  Vector lyapunovAtTau() const;     // V_i(τ_k); empty if not armed
  const Matrix& P() const { return P_; }
  const Matrix& F() const { return F_; }
  const Matrix& H() const { return H_; }

 private:
  // The per-sample path (flow, decide, jump) reuses the buffers below: no heap allocation
  // and O(n² N_v) work per step (the quadratic forms are column-wise, never Eᵀ F E).
  LawValue lawAt(const Matrix& vertices, double t);
  bool resetAt(const Matrix& vertices, double t, const Vector& V_tau);
  // (lyap-trm2), the law, the floor and the interval as one margin, negative exactly when a
  // reset is due (signedMargin); sets floor_blocked_ when only the floor stops it.
  double resetMargin(const LawValue& law, const Matrix& vertices, const Vector& V_tau, double t);
  void quadraticForms(const Matrix& S, const Matrix& vertices, Vector& out);  // e_viᵀ S e_vi
  void arm(const Matrix& vertices, double t);

  Matrix P_, F_, H_;
  SupervisorOptions options_;
  ObserverFlow flow_;        // of N (no input), in the design's domain
  Matrix vertices_;
  double t0_ = 0.0, t_ = 0.0, tau_ = 0.0;
  bool tau_armed_ = false, need_exit_ = false;
  int resets_ = 0, suppressed_by_floor_ = 0;
  double t_last_reset_ = 0.0;
  bool floor_blocked_ = false, was_floor_blocked_ = false;
  Vector V_tau_;                 // valid while tau_armed_
  Matrix work_, end_;            // n×N_v scratch; end_: flowToEvent's state at the step end
  Vector s_, V_, V_entry_;       // N_v scratch; V_entry_: V_i at an entry located in a step
};

}  // namespace reset_uio
