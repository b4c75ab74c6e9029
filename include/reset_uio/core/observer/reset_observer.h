#pragma once
// The hybrid R-UIO of (R-Obs):
//   flow  Z' = N Z + G u + L y,                       x̂ = Z - E y
//   jump  Z⁺ = (M - A_R E C) Z - (I - A_R) M E y,     x̂⁺ = Z⁺ - E y
// which gives the error jump e⁺ = H e with H = A_R - A_R M + M (error-dynamic).
// The flow is exact for u held and y linear between samples (discretization.h); a discrete
// design flows by its sampled map z_{k+1} = N z_k + G u_k + L y_k instead (observer_flow.h),
// and the jump is the same algebra in both domains.
// With an empty A_R it is the C-UIO (C-Obs), and jump() is refused.
#include "reset_uio/core/model/cuio_design.h"
#include "reset_uio/core/observer/observer_config.h"
#include "reset_uio/core/observer/observer_flow.h"

namespace reset_uio {

// (error-dynamic) H = A_R - A_R M + M.
Matrix jumpMatrixH(const Matrix& A_R, const Matrix& M);

class ResetObserver {
 public:
  ResetObserver(const CuioDesign& cuio, const Matrix& C, const Matrix& A_R = Matrix());
  // The design's observer in its domain: the R-UIO with its A_R (with_reset) or the C-UIO.
  ResetObserver(const ObserverConfig& config, bool with_reset);

  // Z(0) = x̂(0) + E y(0), so the observer starts from the estimate x̂(0).
  void initialize(const Vector& x_hat0, const Vector& y0);
  // Advances Z by dt seconds: u held, y linear from y0 to y1 (pass y0 == y1 for ZOH);
  // discrete: one sample, z_k from z_{k-1}, u and y0 = y_{k-1} (y1 unused).
  void flow(double dt, const Vector& u, const Vector& y0, const Vector& y1);
  // (R-Obs) jump with the output y at the reset instant.
  void jump(const Vector& y);

  Vector estimate(const Vector& y) const { return Z_ - E_ * y; }  // x̂ = Z - E y
  const Vector& Z() const { return Z_; }
  void setZ(const Vector& Z) { Z_ = Z; }
  bool canReset() const { return jumpZ_.size() > 0; }
  int n() const { return static_cast<int>(Z_.size()); }

 private:
  Matrix E_, jumpZ_, jumpY_;     // jumpZ_ = M - A_R E C, jumpY_ = -(I - A_R) M E
  Matrix inputMap_;              // [G L]
  ObserverFlow flow_;            // of (N, [G L]), in the design's domain
  Vector Z_, w0_, w1_, work_;    // work_: scratch, so flow() never allocates
};

}  // namespace reset_uio
