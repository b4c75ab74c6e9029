#pragma once
// Continuous-time algebraic Riccati equation (CARE)
//     Aᵀ X + X A - X B R⁻¹ Bᵀ X + Q = 0,   X = Xᵀ ≥ 0 stabilising,
// solved with SLICOT SB02MD (Laub's Schur method on the Hamiltonian), and the discrete-time
// one (DARE)
//     X = Aᵀ X A - Aᵀ X B (R + Bᵀ X B)⁻¹ Bᵀ X A + Q,
// solved with SLICOT SB02OD (Van Dooren's deflating subspaces of the extended pencil; A may
// be singular). The residual is checked after the solve: a result that does not satisfy the
// equation is an error.
#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

struct CareSolution {
  Matrix X;
  double residual = 0.0;  // ‖AᵀX + XA - XBR⁻¹BᵀX + Q‖_F / max(1, ‖X‖_F)
};

// Preconditions: A n×n, B n×k, Q n×n symmetric ≥ 0, R k×k symmetric > 0.
// Throws Error(kSize / kRiccati).
CareSolution solveCare(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R);

struct DareSolution {
  Matrix X;
  double residual = 0.0;  // ‖AᵀXA - AᵀXB(R + BᵀXB)⁻¹BᵀXA + Q - X‖_F / max(1, ‖X‖_F)
};

// Same preconditions and errors as solveCare. The Kalman filter's steady prior covariance
// P = Φ P Φᵀ - Φ P Cᵀ (C P Cᵀ + R)⁻¹ C P Φᵀ + Q is solveDare(Φᵀ, Cᵀ, Q, R).X.
DareSolution solveDare(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R);

// The DARE with a cross term S (n×k):
//     X = AᵀXA - (AᵀXB + S)(R + BᵀXB)⁻¹(AᵀXB + S)ᵀ + Q,
// SB02OD with JOBL = 'N'. R need only be symmetric positive SEMI-definite: the extended
// pencil (JOBB = 'B') never inverts R, only R + BᵀXB must be nonsingular at the solution
// (the minimum-variance UIO's R = J R_w Jᵀ is singular, discrete_uio_design.h). The filter
// form P = APAᵀ - (APCᵀ + S)(CPCᵀ + R)⁻¹(APCᵀ + S)ᵀ + Q is solveDare(Aᵀ, Cᵀ, Q, R, S).X.
// Throws Error(kSize) naming the matrix, Error(kRiccati, "R") if R has a negative
// eigenvalue, Error(kRiccati, "DARE") if SB02OD fails or the residual exceeds 1e-8.
DareSolution solveDare(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R,
                       const Matrix& S);

}  // namespace reset_uio
