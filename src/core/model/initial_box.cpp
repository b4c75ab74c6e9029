#include "reset_uio/core/model/initial_box.h"

#include <sstream>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

void InitialBox::validate(long n, const std::string& field) const {
  if (n < 1) throw Error(ErrorKind::kSize, field + "/lower", "needs at least one entry");
  requireShape(lower, n, 1, field + "/lower");
  requireShape(upper, n, 1, field + "/upper");
  requireFinite(lower, field + "/lower");
  requireFinite(upper, field + "/upper");
  for (long i = 0; i < n; ++i)
    if (lower(i) > upper(i)) {
      std::ostringstream reason;
      reason << "entry " << i + 1 << " is above upper (" << lower(i) << " > " << upper(i) << ")";
      throw Error(ErrorKind::kConfig, field + "/lower", reason.str());
    }
}

std::vector<long> InitialBox::freeAxes(const std::string& field) const {
  validate(lower.size(), field);
  std::vector<long> axes;
  for (long i = 0; i < lower.size(); ++i)
    if (lower(i) < upper(i)) axes.push_back(i);
  if (axes.size() > static_cast<size_t>(kMaxFreeBoxAxes))
    throw Error(ErrorKind::kConfig, field,
                "more than 2^" + std::to_string(kMaxFreeBoxAxes) + " corners; pin measured states");
  return axes;
}

long InitialBox::vertexCount(const std::string& field) const {
  return 1L << freeAxes(field).size();
}

Matrix InitialBox::vertices(const std::string& field) const {
  const std::vector<long> axes = freeAxes(field);
  const long count = 1L << axes.size();
  Matrix corners(lower.size(), count);
  for (long c = 0; c < count; ++c) {
    corners.col(c) = lower;
    for (size_t a = 0; a < axes.size(); ++a)
      if (c & (1L << a)) corners(axes[a], c) = upper(axes[a]);
  }
  return corners;
}

Matrix InitialBox::vertexErrors(const Vector& x_hat0, const std::string& field) const {
  const Matrix corners = vertices(field);
  if (x_hat0.size() != corners.rows())
    throw Error(ErrorKind::kSize, "x_hat0", "must have " + std::to_string(corners.rows()) + " entries");
  return (-corners).colwise() + x_hat0;  // e_vi(0) = x̂(0) - v_i
}

Matrix initialVertexErrors(const Vector& x_hat0, const Vector& lower, const Vector& upper) {
  return InitialBox{lower, upper}.vertexErrors(x_hat0);
}

}  // namespace reset_uio
