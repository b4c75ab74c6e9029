#include "reset_uio/core/observer/reset_observer.h"

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

Matrix jumpMatrixH(const Matrix& A_R, const Matrix& M) {
  return A_R - A_R * M + M;  // (error-dynamic)
}

ResetObserver::ResetObserver(const CuioDesign& cuio, const Matrix& C, const Matrix& A_R)
    : E_(cuio.E) {
  const long n = cuio.N.rows(), p = C.rows();
  requireShape(cuio.E, n, p, "E");
  requireShape(cuio.G, n, -1, "G");
  requireShape(cuio.L, n, p, "L");
  inputMap_.resize(n, cuio.G.cols() + p);
  inputMap_ << cuio.G, cuio.L;
  flow_ = ObserverFlow::continuous(cuio.N, inputMap_);
  if (A_R.size() > 0) {
    requireShape(A_R, n, n, "A_R");
    jumpZ_ = cuio.M - A_R * cuio.E * C;                                   // (R-Obs)
    jumpY_ = -(Matrix::Identity(n, n) - A_R) * cuio.M * cuio.E;           // (R-Obs)
  }
  Z_ = Vector::Zero(n);
  work_ = Vector::Zero(n);
  w0_ = Vector::Zero(inputMap_.cols());
  w1_ = w0_;
}

ResetObserver::ResetObserver(const ObserverConfig& config, bool with_reset)
    : ResetObserver(config.cuio, config.plant.C, with_reset ? config.reset.A_R : Matrix()) {
  flow_ = ObserverFlow(config, FlowInputs::kInputAndOutput);
}

void ResetObserver::initialize(const Vector& x_hat0, const Vector& y0) {
  Z_ = x_hat0 + E_ * y0;  // x̂ = Z - E y
}

void ResetObserver::flow(double dt, const Vector& u, const Vector& y0, const Vector& y1) {
  const long q = inputMap_.cols() - y0.size();
  w0_.head(q) = u;
  w0_.tail(y0.size()) = y0;
  w1_.head(q) = u;
  w1_.tail(y1.size()) = y1;
  const DiscreteStep& s = flow_.step(dt);
  // Z' = N Z + G u + L y, exact for u held and y linear over the step.
  work_.noalias() = s.Phi * Z_;
  work_.noalias() += s.Gamma0 * w0_;
  w1_ -= w0_;
  work_.noalias() += s.Gamma1 * w1_;
  Z_.swap(work_);
}

void ResetObserver::jump(const Vector& y) {
  if (!canReset()) throw Error(ErrorKind::kConfig, "A_R", "this observer has no reset map");
  work_.noalias() = jumpZ_ * Z_;  // (R-Obs) Z⁺ = (M - A_R E C) Z - (I - A_R) M E y
  work_.noalias() += jumpY_ * y;
  Z_.swap(work_);
}

}  // namespace reset_uio
