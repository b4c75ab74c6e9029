#pragma once
// Continuous-time Lyapunov equations
//     A X + X Aᵀ + Q = 0      (solveLyapunov: the controllability / covariance form)
//     Aᵀ X + X A + Q = 0      (solveLyapunovTransposed: the observability / cost form)
// and the discrete-time (Stein) covariance form
//     A X Aᵀ - X + Q = 0      (solveDiscreteLyapunov: x_{k+1} = A x_k + w_k, Cov w = Q)
// solved with SLICOT SB03MD (Bartels–Stewart on the real Schur form of A). Q must be
// symmetric; the unique solution exists when λᵢ(A) + λⱼ(A) ≠ 0 for all i, j (e.g. A Hurwitz,
// then X ≥ 0 whenever Q ≥ 0), for the discrete form when λᵢ(A) λⱼ(A) ≠ 1 (e.g. A Schur).
// The residual is checked after the solve: a result that does not satisfy the equation is
// an error, never a silent answer.
#include <string>

#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

struct LyapunovSolution {
  Matrix X;
  // ‖op(A)ᵀX + X op(A) + Q‖_F / (2‖A‖_F‖X‖_F + ‖Q‖_F): relative (backward-error style).
  double residual = 0.0;
};

// Residual tolerance accepted by both solvers.
constexpr double kLyapunovResidualTolerance = 1e-9;

// A X + X Aᵀ + Q = 0.  A n×n, Q n×n symmetric. `name` prefixes the fields in errors
// (e.g. "Lyapunov Σ" gives "Lyapunov Σ A: ..."). Throws Error(kSize / kNonFinite / kSolver).
LyapunovSolution solveLyapunov(const Matrix& A, const Matrix& Q,
                               const std::string& name = "Lyapunov");

// Aᵀ X + X A + Q = 0.  Same preconditions and errors.
LyapunovSolution solveLyapunovTransposed(const Matrix& A, const Matrix& Q,
                                         const std::string& name = "Lyapunov");

// A X Aᵀ - X + Q = 0 (the stationary covariance of x_{k+1} = A x_k + w_k). Same errors;
// the residual is relative to ‖A‖²‖X‖ + ‖X‖ + ‖Q‖.
LyapunovSolution solveDiscreteLyapunov(const Matrix& A, const Matrix& Q,
                                       const std::string& name = "Stein");

}  // namespace reset_uio
