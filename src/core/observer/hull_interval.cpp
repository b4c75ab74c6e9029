#include "reset_uio/core/observer/hull_interval.h"

#include <string>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

StateInterval hullInterval(const Vector& x_hat, const Matrix& vertex_errors) {
  if (vertex_errors.cols() < 1 || vertex_errors.rows() != x_hat.size())
    throw Error(ErrorKind::kSize, "vertex_errors",
                "is " + std::to_string(vertex_errors.rows()) + "x" + std::to_string(vertex_errors.cols()) +
                    ", expected " + std::to_string(x_hat.size()) + " rows and at least one vertex");
  // x = x̂ - e and e ∈ conv{e_vi}: the extreme entries of the hull are at vertices.
  return {x_hat - vertex_errors.rowwise().maxCoeff(), x_hat - vertex_errors.rowwise().minCoeff()};
}

}  // namespace reset_uio
