#include "reset_uio/core/input/value_bound.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

double designValueScale(const Matrix& C, const Vector& lower, const Vector& upper) {
  const Vector b = lower.cwiseAbs().cwiseMax(upper.cwiseAbs());  // max |x_j| over the box
  double S = 1.0;
  if (b.size() > 0) S = std::max(S, b.maxCoeff());
  if (C.rows() > 0 && C.cols() == b.size()) S = std::max(S, (C.cwiseAbs() * b).maxCoeff());  // max |y_i|
  return S;
}

double resolveMaxAbsValue(const std::optional<double>& given, const Matrix& C, const Vector& lower,
                          const Vector& upper) {
  if (given) return *given;
  const double M = kAutoValueFactor * designValueScale(C, lower, upper);
  if (M <= kMaxAutoValue) return M;
  const double largest = kMaxAutoValue / kAutoValueFactor;  // the largest box scale auto takes
  std::ostringstream out;
  out << "max_abs_value: auto takes boxes up to " << largest << " (|x| and |C x|); give max_abs_value";
  const char* field = firstBeyond(lower, largest) >= 0   ? "initial_state_box/lower"
                      : firstBeyond(upper, largest) >= 0 ? "initial_state_box/upper"
                                                         : "initial_state_box";
  throw Error(ErrorKind::kConfig, field, out.str());
}

double runTimeBound(double M, bool automatic, const Vector& last) {
  if (!automatic || last.size() == 0) return M;
  return std::min(kMaxAutoValue, std::max(M, kAutoValueFactor * last.cwiseAbs().maxCoeff()));
}

long firstBeyond(const Vector& v, double bound) {
  for (long i = 0; i < v.size(); ++i)
    if (!(std::abs(v(i)) <= bound)) return i;
  return -1;
}

void requireWithinBound(const Vector& v, double M, const std::string& field) {
  const long i = firstBeyond(v, M);
  if (i < 0) return;
  std::ostringstream out;
  out << "entry " << i + 1 << " = " << v(i) << " exceeds max_abs_value = " << M
      << " (the plausibility bound: doc/robustness.md)";
  throw Error(ErrorKind::kConfig, field, out.str());
}

}  // namespace reset_uio
