#include "reset_uio/core/diagnosis/unknown_input_estimator.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

namespace {

Matrix inputMatrix(const LinearSystem& sys) {  // [B D], as SampledPlant steps [u; v]
  Matrix BD(sys.n(), sys.q() + sys.m());
  BD << sys.B, sys.D;
  return BD;
}

std::string sizeText(const char* what, long got, long want) {
  std::ostringstream out;
  out << what << " has " << got << " entries, expected " << want;
  return out.str();
}

}  // namespace

const char* toString(UnknownInputStatus status) {
  switch (status) {
    case UnknownInputStatus::kNone: return "none";
    case UnknownInputStatus::kUpdated: return "updated";
    case UnknownInputStatus::kHeldJump: return "held_jump";
    case UnknownInputStatus::kHeldBadInput: return "held_bad_input";
    case UnknownInputStatus::kRankDeficient: return "rank_deficient";
  }
  return "unknown";
}

UnknownInputEstimator::UnknownInputEstimator(const ObserverConfig& config, double filter_time_constant)
    : plant_(config.plant), tau_(filter_time_constant) {
  plant_.validate();
  d_norm_ = plant_.D.size() ? Eigen::JacobiSVD<Matrix>(plant_.D).singularValues()(0) : 0.0;
  if (!(std::isfinite(filter_time_constant) && filter_time_constant >= 0.0))
    throw Error(ErrorKind::kConfig, "unknown_input_filter",
                "must be a finite time constant >= 0 seconds (0 = no filter)");
  flow_ = CachedDiscretizer(plant_.A, inputMatrix(plant_));
  restart();
}

void UnknownInputEstimator::restart() {
  raw_ = filtered_ = Vector::Zero(m());
  x_hat_prev_ = Vector();
  valid_ = has_prev_ = false;
  status_ = UnknownInputStatus::kNone;
  reason_ = "no previous x_hat since the (re)start";
}

bool UnknownInputEstimator::skip(UnknownInputStatus status, std::string reason) {
  status_ = status;
  reason_ = std::move(reason);
  if (status == UnknownInputStatus::kRankDeficient) valid_ = false;
  return false;
}

bool UnknownInputEstimator::pseudoInverse(double dt) {
  const DiscreteStep& step = flow_.step(dt);  // one exponential per distinct period
  if (step.h == pinv_h_) return pinv_ok_;      // the discretizer's cache decides (jitter 1e-12)
  pinv_h_ = step.h;
  const Matrix gamma_v = step.Gamma0.rightCols(m());
  const Eigen::JacobiSVD<Matrix> svd(gamma_v, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Vector& s = svd.singularValues();
  // σ_min(Γ_v) against the scale Γ_v would have without rank loss: h σ_max(D) for short
  // steps (Γ_v ≈ h D), σ_max(D) / ‖A‖ for long ones (a stable A: Γ_v → -A⁻¹ D).
  const double scale = d_norm_ * std::min(step.h, 1.0 / plant_.A.norm());
  rank_ratio_ = m() > 0 && scale > 0.0 ? s(m() - 1) / scale : 0.0;
  pinv_ok_ = m() > 0 && rank_ratio_ > kUnknownInputRankTolerance;
  if (pinv_ok_)  // Γ_v⁺ = V Σ⁻¹ Uᵀ (full column rank)
    gamma_v_pinv_ = svd.matrixV() * s.cwiseInverse().asDiagonal() * svd.matrixU().transpose();
  return pinv_ok_;
}

void UnknownInputEstimator::publish(double dt, const Vector& raw) {
  raw_ = raw;
  if (tau_ > 0.0 && valid_) {
    const double alpha = std::exp(-dt / tau_);  // exact first-order step, raw held over dt
    filtered_ = alpha * filtered_ + (1.0 - alpha) * raw;
  } else {
    filtered_ = raw;  // no filter, or its start at the first raw value
  }
  valid_ = true;
  status_ = UnknownInputStatus::kUpdated;
  reason_.clear();
}

bool UnknownInputEstimator::update(double dt, const Vector& x_hat_prev, const Vector& x_hat,
                                   const Vector& u_prev, bool jumped) {
  using S = UnknownInputStatus;
  const int n = plant_.n(), q = plant_.q();
  if (!(std::isfinite(dt) && dt > 0.0)) return skip(S::kHeldBadInput, "dt must be finite and > 0");
  if (x_hat_prev.size() != n) return skip(S::kHeldBadInput, sizeText("x_hat_prev", x_hat_prev.size(), n));
  if (x_hat.size() != n) return skip(S::kHeldBadInput, sizeText("x_hat", x_hat.size(), n));
  Vector u = u_prev;
  if (u.size() == 0 && (q == 0 || plant_.B.isZero(0.0))) u = Vector::Zero(q);
  if (u.size() != q) return skip(S::kHeldBadInput, sizeText("u", u.size(), q));
  if (!x_hat_prev.allFinite() || !x_hat.allFinite() || !u.allFinite())
    return skip(S::kHeldBadInput, "x_hat or u has NaN/Inf");
  if (jumped) return skip(S::kHeldJump, "the R-UIO jumped inside the interval: x_hat is no flow there, v_hat held");
  if (m() == 0) return skip(S::kRankDeficient, "the plant has no unknown input (D has no columns)");
  if (!flow_.step(dt).Phi.allFinite() || !flow_.step(dt).Gamma0.allFinite()) {
    std::ostringstream out;
    out << "the discretisation over dt = " << dt << " s overflows (no finite e^{A dt})";
    return skip(S::kHeldBadInput, out.str());
  }
  if (!pseudoInverse(dt)) {
    std::ostringstream out;
    out << "Gamma_v has lost column rank at dt = " << dt << " s: sigma_min(Gamma_v) / (|D| min(dt, 1/|A|)) = "
        << rank_ratio_
        << " <= " << kUnknownInputRankTolerance << ", v is not reconstructible from x over this period";
    return skip(S::kRankDeficient, out.str());
  }
  const DiscreteStep& step = flow_.step(dt);
  const Vector d = x_hat - step.Phi * x_hat_prev - step.Gamma0.leftCols(q) * u;
  const Vector raw = gamma_v_pinv_ * d;  // (1)
  if (!raw.allFinite()) return skip(S::kHeldBadInput, "v_hat would be non-finite (x_hat too large)");
  publish(dt, raw);
  return true;
}

bool UnknownInputEstimator::observe(const EstimatorStep& step, const Vector& x_hat, const Vector& u) {
  switch (step.status) {
    case SampleStatus::kRejected:
      return false;
    case SampleStatus::kInitialized:
      restart();
      break;
    case SampleStatus::kFlowed:
    case SampleStatus::kReset: {
      const bool updated = has_prev_ ? update(step.dt, x_hat_prev_, x_hat, u, step.status == SampleStatus::kReset)
                                     : skip(UnknownInputStatus::kNone, "no previous x_hat since the (re)start");
      x_hat_prev_ = x_hat;
      has_prev_ = x_hat.allFinite();
      return updated;
    }
  }
  x_hat_prev_ = x_hat;
  has_prev_ = x_hat.allFinite();
  return false;
}

}  // namespace reset_uio
