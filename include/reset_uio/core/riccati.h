#pragma once
// Continuous-time algebraic Riccati equation (CARE)
//     Aᵀ X + X A - X B R⁻¹ Bᵀ X + Q = 0,   X = Xᵀ ≥ 0 stabilising,
// solved with SLICOT SB02MD (Laub's Schur method on the Hamiltonian). The residual is
// checked after the solve: a result that does not satisfy the equation is an error.
#include "reset_uio/core/linear_system.h"

namespace reset_uio {

struct CareSolution {
  Matrix X;
  double residual = 0.0;  // ‖AᵀX + XA - XBR⁻¹BᵀX + Q‖_F / max(1, ‖X‖_F)
};

// Preconditions: A n×n, B n×k, Q n×n symmetric ≥ 0, R k×k symmetric > 0.
// Throws Error(kSize / kRiccati).
CareSolution solveCare(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R);

}  // namespace reset_uio
