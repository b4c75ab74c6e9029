#pragma once
// State-feedback pole assignment: F such that A + B F has the wanted eigenvalues, by SLICOT
// SB01BD (Varga's Schur method: the real Schur form of A is reordered and the eigenvalues are
// moved one or two at a time, numerically stable where Ackermann's formula is not).
// The observer use is the dual: eigenvalues of MΦ - K C from A = (MΦ)ᵀ, B = Cᵀ, K = -Fᵀ.
#include <vector>

#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

struct PolePlacement {
  Matrix F;           // m×n feedback, A + B F
  int assigned = 0;   // eigenvalues moved (NAP)
  int uncontrollable = 0;  // eigenvalues left where they are: (A, B) cannot move them (NUP)
  int unstable_steps = 0;  // SB01BD's IWARN: steps that violated its numerical stability test
};

// Discrete time: every eigenvalue of A is assigned (none is kept by a stability bound); `poles`
// lists n wanted eigenvalues, real here (complex pairs are not needed by the callers).
// Error(kSize) naming "pole A"/"pole B"/"poles", Error(kSolver, "pole placement") on INFO ≠ 0.
PolePlacement placePolesDiscrete(const Matrix& A, const Matrix& B, const std::vector<double>& poles);

}  // namespace reset_uio
