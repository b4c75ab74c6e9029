#include "output_format.h"

#include <cmath>
#include <iomanip>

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
