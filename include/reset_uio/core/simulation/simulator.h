#pragma once
// Exact hybrid simulation of the plant (general-sys) with the C-UIO (baseline) and the
// R-UIO from the same x(0): the plant and each observer flow together by the exact
// discretisation of [x; Z]' = [[A, 0], [L C, N]] [x; Z] + [[B, D], [G, 0]] [u; v] with u, v
// held over a step; the R-UIO is driven by the very ResetObserver + VertexSupervisor the
// node runs, and its reset instants are located inside a step (flowToEvent), so results
// do not depend on dt. Errors flow by e' = N e exactly, which metrics.h integrates.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "reset_uio/core/numerics/metrics.h"
#include "reset_uio/core/observer/observer_config.h"
#include "reset_uio/core/observer/output_initialization.h"
#include "reset_uio/core/observer/reset_event.h"
#include "reset_uio/core/observer/vertex_supervisor.h"

namespace reset_uio {

using SignalFn = std::function<Vector(double t)>;  // u(t) or v(t); empty = zero
// fn(t), zero for an empty fn; Error(kSize, name) unless it has `size` entries.
Vector signalAt(const SignalFn& fn, double t, long size, const char* name);

struct SimulationOptions {
  Vector x0;                     // true initial state
  Vector x_hat0;                 // observer's initial estimate (empty = 0; unused when from_output)
  // from_output: x̂(0) and the vertices from y(0) (output_initialization.h); the exact path
  // has no noise, so the vertices lie on the box's face through y(0) = C x(0)
  InitialEstimate x_hat0_mode = InitialEstimate::kGiven;
  double slab_k = kDefaultSlabK;  // the sampled path's slab half-width in noise stds
  Vector box_lower, box_upper;   // the known box of x(0) (Assumption 1)
  SupervisorOptions supervisor;
  SettlingOptions settling;
  double t_end = 20.0;
  double dt = 1e-2;              // recording/step size; resets are located inside a step
  SignalFn u, v;
  bool record = true;            // keep the trajectory (off for Monte Carlo)
  void validate(int n) const;    // Error(kConfig/kSize) naming the member ("x0", "t_end", ...)
};

struct Trajectory {
  std::vector<double> t;
  std::vector<Vector> x, x_hat, x_hat_baseline, e, V, s;  // V, s per vertex
  std::vector<Matrix> vertices;                            // e_vi as columns
  // simulate() only (the exact path, hull_interval.h): the certified intervals of the R-UIO
  // (its jumping vertices) and of the C-UIO (the vertices flowed without jumps); else empty.
  std::vector<Vector> x_lower, x_upper, x_lower_baseline, x_upper_baseline;
  // simulateSampled() with Kalman baselines only (kalman_baselines.h), else empty:
  std::vector<Vector> x_hat_kf, x_hat_gdm, v_hat_gdm;      // v̂: d̂_{k-1} of Gillijns-De Moor
  // The residual r = y - C x̂ of the R-UIO (both paths); simulateSampled() also the fault-
  // diagnosis outputs of diagnosis_outputs.h (default options): the true v and v̂ over the
  // interval ending at t (NaN where unknown), the detector's threshold and alarm (0/1), as
  // 1-entry vectors.
  std::vector<Vector> residual, v, v_hat, residual_threshold, fault;
};

struct RunMetrics {
  double l2_norm = 0.0;
  double settling_time = 0.0;
  // Set by simulateSampled() only (sampled_simulation.h): ‖e‖₂ over the transient window
  // and the RMS of ‖e‖ after it.
  double transient_l2 = 0.0, steady_rms = 0.0;
};

struct SimulationResult {
  RunMetrics baseline, reset;
  // simulateSampled() with SamplingOptions::kalman: the augmented Kalman filter's and the
  // Gillijns-De Moor filter's indices on the same samples; empty when off.
  std::optional<RunMetrics> kalman, gdm;
  std::vector<ResetRecord> resets;
  double v_floor = 0.0;           // V_floor in force (simulateSampled; 0 on the exact path)
  double firstResetTime() const;  // NaN without a reset
  Vector x_hat0;                  // the x̂(0) the observers started from
  std::string start_note;         // InitialVertexSet::note of the start (fallback, moved)
  Trajectory trajectory;
};

// The exact (continuous) path; Error(kConfig, "domain") for a discrete design, which has a
// map at its sample instants only (simulateSampled runs it).
SimulationResult simulate(const ObserverConfig& config, const SimulationOptions& options);

}  // namespace reset_uio
