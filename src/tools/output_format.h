#pragma once
// Shared output helpers of ruio_design: Eigen ↔ JSON and readable matrix printing.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include <Eigen/Dense>

namespace reset_uio::tools {

nlohmann::json toJson(const Eigen::MatrixXd& M);   // list of rows
nlohmann::json toJson(const Eigen::VectorXd& v);   // flat list
nlohmann::json numberOrNull(double value);          // NaN/Inf → null (valid JSON)
std::string vectorText(const Eigen::VectorXd& v);  // "(1.5, -0.25)", formatShort entries
void printMatrix(std::ostream& out, const std::string& name, const Eigen::MatrixXd& M);

}  // namespace reset_uio::tools
