#pragma once
// A small wrapper around CSDP (Borchers, libsdp-dev, EPL) for block-diagonal LMIs:
//   minimise cᵀy  over y ∈ Rᵐ  subject to  S_b(y) = F0_b + Σ_i y_i F_ib ⪰ 0,  b = 1..B,
// i.e. CSDP's dual problem with A_i = F_i and C = -F0 (its primal is
// max tr(C X) s.t. tr(A_i X) = c_i, X ⪰ 0). Strict LMIs are the caller's business
// (add a margin variable). The wrapper never reads `param.csdp` from the working
// directory, never prints, and never lets CSDP exit() on malformed input: shapes,
// symmetry and finiteness are checked here first, and variables that appear in no block
// are removed before the call (their value is 0; with a non-zero cost the problem is
// unbounded and reported so).
// Thread safety: CSDP keeps a `static double **work` in op_o() (dense blocks), so two
// solves must never run at the same time in one process; solveSdp() serialises callers
// with a mutex. Parallel grids run in separate processes (lmi_design.h).
#include <string>
#include <vector>

#include "reset_uio/core/linear_system.h"

namespace reset_uio {

// One LMI block S_b(y) = F0 + Σ_i y_i F[i] ⪰ 0 (all symmetric, same size).
struct LmiBlock {
  std::string name;          // for error messages, e.g. "LMI-stab1"
  Matrix F0;                 // constant term
  std::vector<Matrix> F;     // one per variable (size = number of variables)
};

struct SdpProblem {
  Vector cost;                   // c (size m = number of variables)
  std::vector<LmiBlock> blocks;  // at least one
};

struct SdpOptions {
  // CSDP's own defaults (its initparams()), set in code.
  double axtol = 1e-8, atytol = 1e-8, objtol = 1e-8;
  double pinftol = 1e8, dinftol = 1e8;
  int maxiter = 100;
  double minstepfrac = 0.90, maxstepfrac = 0.97, minstepp = 1e-8, minstepd = 1e-8;
  int usexzgap = 1, tweakgap = 0, affine = 0, perturbobj = 1, fastmode = 0;
  int printlevel = 0;   // CSDP's printing on stdout; 0 = silent
};

enum class SdpStatus {
  kSolved,            // CSDP code 0
  kReducedAccuracy,   // code 3: solved to reduced accuracy (y still usable, re-check it)
  kUnbounded,         // code 1 (CSDP primal infeasible): the LMI objective is unbounded below
  kInfeasible,        // code 2 (CSDP dual infeasible): no y satisfies the LMIs
  kFailed             // codes 4..: iteration limit, stuck, numerical trouble
};

const char* toString(SdpStatus status);

struct SdpResult {
  SdpStatus status = SdpStatus::kFailed;
  int csdp_code = -1;
  Vector y;                    // the variables (size m); meaningful for kSolved / kReducedAccuracy
  double objective = 0.0;      // cᵀy
  double primal_objective = 0.0, dual_objective = 0.0;  // CSDP's pobj, dobj
  bool usable() const {
    return status == SdpStatus::kSolved || status == SdpStatus::kReducedAccuracy;
  }
};

// Evaluates S_b(y) for block b.
Matrix evaluateBlock(const LmiBlock& block, const Vector& y);

// Throws Error(kSize / kNonFinite / kConfig) naming the block and the variable on
// malformed input; solver trouble is reported in the status, not thrown.
SdpResult solveSdp(const SdpProblem& problem, const SdpOptions& options = {});

}  // namespace reset_uio
