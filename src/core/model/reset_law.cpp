#include "reset_uio/core/model/reset_law.h"

#include <cmath>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

namespace {
double spectralNorm(const Matrix& vertices) {
  if (vertices.size() == 0) return 0.0;
  // ‖E_v‖₂² = λ_max(E_vᵀ E_v) or of E_v E_vᵀ, whichever is smaller.
  const Matrix gram = vertices.rows() <= vertices.cols() ? Matrix(vertices * vertices.transpose())
                                                         : Matrix(vertices.transpose() * vertices);
  return std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Matrix>(gram, Eigen::EigenvaluesOnly)
                                     .eigenvalues()
                                     .maxCoeff()));
}
}  // namespace

LawValue evaluateLaw(ResetLaw law, const Vector& s, const Matrix& vertices, double t,
                     int resets_so_far) {
  LawValue v;
  switch (law) {
    case ResetLaw::kMax:  // (reset-laws) 1
      v.lhs = s.maxCoeff();
      break;
    case ResetLaw::kSum:  // (reset-laws) 2
      v.lhs = s.sum();
      break;
    case ResetLaw::kMaxNormDecay:  // (reset-laws) 3
      v.lhs = s.maxCoeff();
      v.rhs = spectralNorm(vertices) * std::exp(-t);
      break;
    case ResetLaw::kSumNormFirst:  // (reset-laws) 4
      v.lhs = s.sum();
      v.rhs = resets_so_far == 0 ? spectralNorm(vertices) : 0.0;
      break;
  }
  return v;
}

ResetLaw resetLawFromInt(int law, const std::string& field) {
  if (law < kFirstResetLaw || law > kLastResetLaw)
    throw Error(ErrorKind::kConfig, field, "must be 1, 2, 3 or 4 (got " + std::to_string(law) + ")");
  return static_cast<ResetLaw>(law);
}

std::string describe(ResetLaw law) {
  switch (law) {
    case ResetLaw::kMax: return "1: max_i s_i < 0 (proven, Theorem 3)";
    case ResetLaw::kSum: return "2: sum_i s_i < 0 (unproven)";
    case ResetLaw::kMaxNormDecay: return "3: max_i s_i < ||E_v||_2 exp(-t) (unproven)";
    case ResetLaw::kSumNormFirst: return "4: sum_i s_i < ||E_v||_2 before the first reset, < 0 after (unproven)";
  }
  return "?";
}

bool isProven(ResetLaw law) { return law == ResetLaw::kMax; }

}  // namespace reset_uio
