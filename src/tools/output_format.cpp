#include "output_format.h"

#include <cmath>
#include <iomanip>

#include "reset_uio/core/common/number_text.h"

namespace reset_uio::tools {

nlohmann::json toJson(const Eigen::MatrixXd& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (long i = 0; i < M.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (long j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json toJson(const Eigen::VectorXd& v) {
  nlohmann::json list = nlohmann::json::array();
  for (long i = 0; i < v.size(); ++i) list.push_back(v(i));
  return list;
}

nlohmann::json numberOrNull(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

std::string vectorText(const Eigen::VectorXd& v) {
  std::string out = "(";
  for (long i = 0; i < v.size(); ++i) out += (i ? ", " : "") + formatShort(v(i));
  return out + ")";
}

void printMatrix(std::ostream& out, const std::string& name, const Eigen::MatrixXd& M) {
  out << name << " (" << M.rows() << "x" << M.cols() << ") =\n";
  const auto flags = out.flags();
  for (long i = 0; i < M.rows(); ++i) {
    out << "  ";
    for (long j = 0; j < M.cols(); ++j) out << std::setw(11) << std::fixed << std::setprecision(5) << M(i, j);
    out << "\n";
  }
  out.flags(flags);
}

}  // namespace reset_uio::tools
