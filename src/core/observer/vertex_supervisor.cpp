#include "reset_uio/core/observer/vertex_supervisor.h"

#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "reset_uio/core/common/errors.h"
#include "core/numerics/event_location.h"

namespace reset_uio {

void SupervisorOptions::validate() const {
  if (!(epsilon > 0.0 && epsilon < 1.0))
    throw Error(ErrorKind::kConfig, "epsilon", "must lie in (0, 1) (lyap-trm2), got " +
                                                   std::to_string(epsilon));
  resetLawFromInt(static_cast<int>(law));
  if (!(std::isfinite(v_floor) && v_floor >= 0.0))
    throw Error(ErrorKind::kConfig, "reset_floor", "must be a finite V >= 0 (0 = off), got " +
                                                       std::to_string(v_floor));
  if (!(std::isfinite(min_reset_interval) && min_reset_interval >= 0.0))
    throw Error(ErrorKind::kConfig, "min_reset_interval",
                "must be a finite number of seconds >= 0 (0 = off), got " +
                    std::to_string(min_reset_interval));
}

VertexSupervisor::VertexSupervisor(const Matrix& N, const Matrix& P, const Matrix& F,
                                   const Matrix& H, SupervisorOptions options)
    : P_(P), F_(F), H_(H), options_(options), flow_(ObserverFlow::continuous(N, Matrix::Zero(N.rows(), 0))) {
  const long n = N.rows();
  requireShape(N, n, n, "N");
  requireShape(P, n, n, "P");
  requireShape(F, n, n, "F");
  requireShape(H, n, n, "H");
  options_.validate();
}

VertexSupervisor::VertexSupervisor(const ObserverConfig& config, SupervisorOptions options)
    : VertexSupervisor(config.cuio.N, config.reset.P, config.reset.F, config.H, options) {
  flow_ = ObserverFlow(config, FlowInputs::kNone);
}

void VertexSupervisor::setOptions(const SupervisorOptions& options) {
  options.validate();
  options_ = options;
}

void VertexSupervisor::initialize(const Matrix& vertex_errors, double t0) {
  requireShape(vertex_errors, P_.rows(), -1, "vertex errors");
  if (vertex_errors.cols() < 1) throw Error(ErrorKind::kSize, "vertex errors", "need at least one vertex");
  requireFinite(vertex_errors, "vertex errors");
  vertices_ = vertex_errors;
  t0_ = t_ = t0;
  tau_ = t0;
  tau_armed_ = need_exit_ = false;
  resets_ = suppressed_by_floor_ = 0;
  t_last_reset_ = t0;
  floor_blocked_ = was_floor_blocked_ = false;
  V_tau_.setZero(vertex_errors.cols());
  work_.setZero(vertex_errors.rows(), vertex_errors.cols());
  end_.setZero(vertex_errors.rows(), vertex_errors.cols());
  V_entry_.setZero(vertex_errors.cols());
  s_.setZero(vertex_errors.cols());
  V_.setZero(vertex_errors.cols());
}

void VertexSupervisor::flow(double dt) {
  work_.noalias() = flow_.step(dt).Phi * vertices_;  // e_vi' = N e_vi
  vertices_.swap(work_);
  t_ += dt;
}

Vector VertexSupervisor::lyapunov() const {
  return (P_ * vertices_).cwiseProduct(vertices_).colwise().sum().transpose();
}
Vector VertexSupervisor::sector() const {
  return (F_ * vertices_).cwiseProduct(vertices_).colwise().sum().transpose();
}
Vector VertexSupervisor::lyapunovAtTau() const { return tau_armed_ ? V_tau_ : Vector(); }

void VertexSupervisor::quadraticForms(const Matrix& S, const Matrix& vertices, Vector& out) {
  if (work_.rows() != vertices.rows() || work_.cols() != vertices.cols())
    work_.resize(vertices.rows(), vertices.cols());
  work_.noalias() = S * vertices;
  out.resize(vertices.cols());
  for (long i = 0; i < vertices.cols(); ++i) out(i) = vertices.col(i).dot(work_.col(i));
}

LawValue VertexSupervisor::lawAt(const Matrix& vertices, double t) {
  quadraticForms(F_, vertices, s_);  // s_i = e_viᵀ F e_vi
  return evaluateLaw(options_.law, s_, vertices, t - t0_, resets_);
}

double VertexSupervisor::resetMargin(const LawValue& law, const Matrix& vertices, const Vector& V_tau,
                                     double t) {
  quadraticForms(P_, vertices, V_);
  // Theorem 2, eq. (lyap-trm2) for every vertex (jump_all): V_i ≤ (1 - ε) V_i(τ_k).
  const double drop = (V_.array() - (1.0 - options_.epsilon) * V_tau.array()).maxCoeff();
  bool holds = law.holds() && drop <= 0.0;
  double margin = std::max(law.lhs - law.rhs, drop);
  // The terms below are skipped when off, so the paper's margin stays bit-identical.
  if (options_.min_reset_interval > 0.0 && resets_ > 0) {
    const double wait = t_last_reset_ + options_.min_reset_interval - t;  // t ≥ t_k + T_min
    holds = holds && wait <= 0.0;
    margin = std::max(margin, wait);
  }
  if (options_.v_floor > 0.0) {
    const double floor = options_.v_floor - V_.maxCoeff();  // max_i V_i > V_floor
    floor_blocked_ = holds && !(floor < 0.0);
    holds = holds && floor < 0.0;
    margin = std::max(margin, floor);
  }
  return signedMargin(holds, margin);
}

bool VertexSupervisor::resetAt(const Matrix& vertices, double t, const Vector& V_tau) {
  floor_blocked_ = false;
  if (!options_.enable_reset || V_tau.size() == 0) return false;
  const LawValue law = lawAt(vertices, t);
  return law.holds() && resetMargin(law, vertices, V_tau, t) < 0.0;
}

void VertexSupervisor::arm(const Matrix& vertices, double t) {
  tau_armed_ = true;
  tau_ = t;  // (TAU_K)
  quadraticForms(P_, vertices, V_tau_);
}

SupervisorDecision VertexSupervisor::decide() {
  SupervisorDecision d;
  d.law = lawAt(vertices_, t_);
  if (!d.law.holds()) need_exit_ = false;
  if (!tau_armed_ && d.law.holds() && !need_exit_) arm(vertices_, t_);
  d.tau_armed = tau_armed_;
  floor_blocked_ = false;
  d.reset = tau_armed_ && resetAt(vertices_, t_, V_tau_);
  d.suppressed_by_floor = !d.reset && floor_blocked_;
  if (d.suppressed_by_floor && !was_floor_blocked_) ++suppressed_by_floor_;  // once per onset
  was_floor_blocked_ = d.suppressed_by_floor;
  return d;
}

void VertexSupervisor::jump() {
  work_.noalias() = H_ * vertices_;  // e_vi⁺ = H e_vi, all vertices together (Theorem 3)
  vertices_.swap(work_);
  ++resets_;
  t_last_reset_ = t_;
  tau_armed_ = false;
  const bool inside = lawAt(vertices_, t_).holds();
  if (inside && options_.rearm == TauRearm::kImmediate) arm(vertices_, t_);  // τ_{k+1} = t_k
  need_exit_ = inside && options_.rearm == TauRearm::kFreshEntry;
}

double VertexSupervisor::flowToEvent(double h, double time_tol) {
  // Without an event inside the step this is flow(h) + two law checks: no heap allocation
  // (laws 1, 2) as the end state goes to end_. Locating an event costs one e^{N s} per
  // evaluation of its margin (event_location.h).
  if (flow_.discrete()) {  // resets at the sample instants only
    flow(h);
    return h;
  }
  end_.noalias() = flow_.step(h).Phi * vertices_;
  const auto at = [&](double s) -> Matrix { return (flow_.N() * s).exp() * vertices_; };
  const auto lawMargin = [&](const Matrix& E, double s) {
    const LawValue law = lawAt(E, t_ + s);
    return signedMargin(law.holds(), law.lhs - law.rhs);
  };
  double lo = 0.0, tau_entry = tau_;
  bool entered = false;
  Matrix at_entry;  // the vertices at a located entry (allocated only then)
  // An entry into the law's set inside the step arms τ_k at the located entry instant.
  if (!tau_armed_ && !need_exit_ && lawAt(end_, t_ + h).holds()) {
    lo = locateSwitch([&](double s) { return lawMargin(at(s), s); }, 0.0, h,
                      lawMargin(vertices_, 0.0), lawMargin(end_, h), time_tol);
    entered = true;
    tau_entry = t_ + lo;  // (TAU_K)
    at_entry = at(lo);
    quadraticForms(P_, at_entry, V_entry_);
  }
  const Vector& V_tau = entered ? V_entry_ : V_tau_;
  double flowed = h;
  if ((tau_armed_ || entered) && resetAt(end_, t_ + h, V_tau)) {
    const auto margin = [&](const Matrix& E, double s) {
      return resetMargin(lawAt(E, t_ + s), E, V_tau, t_ + s);
    };
    const double m_lo = margin(entered ? at_entry : vertices_, lo);
    flowed = locateSwitch([&](double s) { return margin(at(s), s); }, lo, h, m_lo,
                          margin(end_, h), time_tol);
  }
  if (entered) {
    tau_armed_ = true;
    tau_ = tau_entry;
    V_tau_.swap(V_entry_);
  }
  if (flowed == h)
    vertices_.swap(end_);
  else
    vertices_ = at(flowed);
  t_ += flowed;
  return flowed;
}

}  // namespace reset_uio
