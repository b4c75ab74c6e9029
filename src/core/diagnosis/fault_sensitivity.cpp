#include "reset_uio/core/diagnosis/fault_sensitivity.h"

#include <algorithm>

namespace reset_uio {

namespace {

double relative(double value, double scale) { return scale > 0.0 ? value / scale : 0.0; }

// The transfer function direct + C (sI - N)⁻¹ b: its largest relative Markov parameter
// (direct term included), k = 0..n-1; scale_b = the norms b is made of (‖M‖‖B_j‖, ‖L‖).
double markovRelative(const Matrix& C, const Matrix& N, const Vector& b, double scale_b,
                      const Vector& direct, double scale_direct) {
  double worst = relative(direct.norm(), scale_direct);
  Vector w = b;
  double scale = C.norm() * scale_b;
  for (long k = 0; k < N.rows(); ++k) {
    worst = std::max(worst, relative((C * w).norm(), scale));  // C N^k b
    w = N * w;
    scale *= N.norm();
  }
  return worst;
}

FaultDirection classify(FaultDirection d) {
  d.dc_gain_norm = d.dc_gain.norm();
  if (!(d.markov_relative > kFaultGainTolerance)) d.visibility = FaultVisibility::kNotDetectable;
  else if (d.dc_relative > kFaultGainTolerance) d.visibility = FaultVisibility::kPersistent;
  else d.visibility = FaultVisibility::kTransientOnly;
  return d;
}

}  // namespace

const char* toString(FaultVisibility visibility) {
  switch (visibility) {
    case FaultVisibility::kPersistent: return "persistent";
    case FaultVisibility::kTransientOnly: return "transient only";
    case FaultVisibility::kNotDetectable: return "not detectable";
  }
  return "unknown";
}

std::vector<FaultDirection> faultSensitivity(const ObserverConfig& config) {
  config.validate();
  const LinearSystem& sys = config.plant;
  const CuioDesign& d = config.cuio;
  const Matrix& C = sys.C;
  const int p = sys.p();
  const Eigen::PartialPivLU<Matrix> lu(d.N);  // N Hurwitz: invertible
  const double inv_norm = lu.inverse().norm();
  std::vector<FaultDirection> out;
  for (int j = 0; j < sys.q(); ++j) {  // r(s) = C (sI - N)⁻¹ M B_j
    FaultDirection f;
    f.kind = FaultKind::kActuator;
    f.index = j;
    f.name = "u_" + std::to_string(j + 1);
    const Vector b = d.M * sys.B.col(j);
    const double scale_b = d.M.norm() * sys.B.col(j).norm();
    f.dc_gain = -C * lu.solve(b);  // -C N⁻¹ M B_j
    f.dc_relative = relative(f.dc_gain.norm(), C.norm() * inv_norm * scale_b);
    f.markov_relative = markovRelative(C, d.N, b, scale_b, Vector::Zero(p), 1.0);
    out.push_back(classify(f));
  }
  const Matrix direct = Matrix::Identity(p, p) + C * d.E;  // I + C E
  const double scale_direct = 1.0 + C.norm() * d.E.norm();
  for (int j = 0; j < p; ++j) {  // r(s) = [(I + C E) - C (sI - N)⁻¹ L] e_j
    FaultDirection f;
    f.kind = FaultKind::kSensor;
    f.index = j;
    f.name = "y_" + std::to_string(j + 1);
    const Vector l = d.L.col(j);
    f.dc_gain = direct.col(j) + C * lu.solve(l);  // (I + C E + C N⁻¹ L) e_j
    f.dc_relative = relative(f.dc_gain.norm(), scale_direct + C.norm() * inv_norm * d.L.norm());
    f.markov_relative = markovRelative(C, d.N, l, d.L.norm(), direct.col(j), scale_direct);
    out.push_back(classify(f));
  }
  return out;
}

}  // namespace reset_uio
