#include "reset_uio/core/observer/reset_event.h"

namespace reset_uio {

ResetRecord jumpTogether(ResetObserver& observer, VertexSupervisor& supervisor, const Vector& y) {
  ResetRecord record;
  record.V_before = supervisor.lyapunov();
  record.V_tau = supervisor.lyapunovAtTau();
  record.x_hat_before = observer.estimate(y);
  observer.jump(y);    // (R-Obs) Z⁺ = (M - A_R E C) Z - (I - A_R) M E y
  supervisor.jump();   // e_vi⁺ = H e_vi, all vertices together (Theorem 3)
  record.index = supervisor.resetCount();
  record.t = supervisor.time();
  record.V_after = supervisor.lyapunov();
  record.x_hat_after = observer.estimate(y);
  return record;
}

}  // namespace reset_uio
