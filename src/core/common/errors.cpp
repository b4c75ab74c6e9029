#include "reset_uio/core/common/errors.h"

namespace reset_uio {

const char* toString(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kSize: return "size";
    case ErrorKind::kNonFinite: return "non-finite";
    case ErrorKind::kRank: return "rank";
    case ErrorKind::kDetectability: return "detectability";
    case ErrorKind::kNotHurwitz: return "not Hurwitz";
    case ErrorKind::kRiccati: return "riccati";
    case ErrorKind::kConfig: return "config";
    case ErrorKind::kInfeasible: return "infeasible";
    case ErrorKind::kSolver: return "solver";
    case ErrorKind::kInput: return "input";
    case ErrorKind::kIo: return "I/O";
  }
  return "error";
}

Error::Error(ErrorKind kind, std::string field, const std::string& reason)
    : std::runtime_error(field.empty() ? reason : field + ": " + reason),
      kind_(kind),
      field_(std::move(field)),
      reason_(reason) {}

}  // namespace reset_uio
