#pragma once
// One reset of the R-UIO as both the offline simulator and the sampled estimator perform
// it: the observer jumps by (R-Obs) and every vertex by e_vi⁺ = H e_vi at the same instant
// (Theorem 3, jump_all), and the event is recorded with the V_i around it.
#include "reset_uio/core/observer/reset_observer.h"
#include "reset_uio/core/observer/vertex_supervisor.h"

namespace reset_uio {

struct ResetRecord {
  int index = 0;                 // k = 1, 2, ...
  double t = 0.0;                // the supervisor's time of the jump (seconds since its t0)
  Vector V_before, V_after, V_tau;
  Vector x_hat_before, x_hat_after;
};

// Jumps observer and supervisor together at the output y(t_k); call when decide() says reset.
ResetRecord jumpTogether(ResetObserver& observer, VertexSupervisor& supervisor, const Vector& y);

}  // namespace reset_uio
