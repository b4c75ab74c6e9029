#pragma once
// Typed errors of the core. Every error names the offending field (a matrix, a YAML key,
// an option of the core's structs such as "t_end", or a file) and says what was expected,
// so a user knows what to change. The core knows no command line: ruio_design maps an
// option to the flag that set it (src/tools/command.h).
#include <stdexcept>
#include <string>

namespace reset_uio {

enum class ErrorKind {
  kSize,            // a matrix or vector has the wrong shape
  kNonFinite,       // NaN or Inf where a number was expected
  kRank,            // (UIO-Cond) rank conditions: D full column rank, rank(CD) = rank(D)
  kDetectability,   // (C, MA) not detectable (PBH test)
  kNotHurwitz,      // N = MA - KC not Hurwitz
  kRiccati,         // CARE solver failed or residual too large
  kConfig,          // missing/malformed YAML key or bad option value
  kInfeasible,      // LMI problem infeasible / no feasible grid point
  kSolver,          // numerical solver failure (SDP, Ceres)
  kInput,           // bad run-time input (stamps, sample sizes)
  kIo               // a file cannot be read or written (field = the path)
};

const char* toString(ErrorKind kind);

// The single exception type of the core: kind() for programs, what() for people.
class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, std::string field, const std::string& reason);
  ErrorKind kind() const { return kind_; }
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  ErrorKind kind_;
  std::string field_, reason_;
};

}  // namespace reset_uio
