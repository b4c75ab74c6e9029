#pragma once
// Block-diagonal LMIs on one of two interior-point SDP solvers, chosen per solve
// (SdpOptions::backend) among those built in (CMake RESET_UIO_SDP, doc/install.md):
//   minimise cᵀy  over y ∈ Rᵐ  subject to  S_b(y) = F0_b + Σ_i y_i F_ib ⪰ 0,  b = 1..B.
// CSDP (Borchers, libsdp-dev, EPL): CSDP's dual problem with A_i = F_i and C = -F0 (its
//   primal is max tr(C X) s.t. tr(A_i X) = c_i, X ⪰ 0); src/core/numerics/sdp_csdp.cpp.
// DSDP (Benson-Ye, libdsdp-dev, BSD-like): DSDP's (D) max bᵀy s.t. C - Σ y_i A_i ⪰ 0 with
//   b = -c, C = F0, A_i = -F_i; src/core/numerics/sdp_dsdp.cpp (Ubuntu 20.04 has DSDP, not CSDP).
// Strict LMIs are the caller's business (add a margin variable). The wrapper never reads
// `param.csdp` from the working directory, never prints, and never lets a solver exit() on
// malformed input: shapes, symmetry and finiteness are checked here first, and variables
// that appear in no block are removed before the call (their value is 0; with a non-zero
// cost the problem is unbounded and reported so).
// Thread safety: CSDP keeps a `static double **work` in op_o() (dense blocks) and DSDP a
// static event log, so two solves must never run at the same time in one process;
// solveSdp() serialises callers with a mutex. Parallel grids run in separate processes
// (lmi_design.h).
#include <string>
#include <vector>

#include "reset_uio/core/model/linear_system.h"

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

// The solvers solveSdp can run; which are built is fixed at configure time.
enum class SdpBackend { kCsdp, kDsdp };
const char* toString(SdpBackend backend);  // "csdp", "dsdp"
bool sdpBackendBuilt(SdpBackend backend);
std::vector<SdpBackend> builtSdpBackends();  // CSDP first
// The configured default: RESET_UIO_SDP's only backend, CSDP when both are built.
SdpBackend defaultSdpBackend();
// Error(kConfig, field) for a name that is no backend or one not built in, naming the built ones.
SdpBackend sdpBackendFromString(const std::string& name, const std::string& field = "sdp");

struct SdpOptions {
  SdpBackend backend = defaultSdpBackend();
  // CSDP's own defaults (its initparams()), set in code.
  double axtol = 1e-8, atytol = 1e-8, objtol = 1e-8;
  double pinftol = 1e8, dinftol = 1e8;
  int maxiter = 100;
  double minstepfrac = 0.90, maxstepfrac = 0.97, minstepp = 1e-8, minstepd = 1e-8;
  int usexzgap = 1, tweakgap = 0, affine = 0, perturbobj = 1, fastmode = 0;
  int printlevel = 0;   // CSDP's printing on stdout; 0 = silent
  // DSDP: relative duality gap to stop at (DSDP's default 1e-6, tightened towards CSDP's
  // objtol so both return the same t to ~1e-7) and the iteration limit (DSDP's default).
  double dsdp_gaptol = 1e-7;
  int dsdp_maxit = 500;
};

// The same verdicts from both solvers (CSDP return code; DSDP solution type + stop reason).
enum class SdpStatus {
  kSolved,            // CSDP 0; DSDP converged, (P) and (D) feasible
  kReducedAccuracy,   // CSDP 3; DSDP stopped early (small steps, iteration limit, numerical
                      // error) at a y every block accepts: usable, re-check it
  kUnbounded,         // CSDP 1 (primal infeasible); DSDP_UNBOUNDED: the objective is unbounded below
  kInfeasible,        // CSDP 2 (dual infeasible); DSDP_INFEASIBLE: no y satisfies the LMIs
  kFailed             // CSDP 4..; DSDP stopped early at a y outside the LMIs, or an error code
};

const char* toString(SdpStatus status);

struct SdpResult {
  SdpStatus status = SdpStatus::kFailed;
  SdpBackend backend = SdpBackend::kCsdp;  // the solver that ran
  int solver_code = -1;        // CSDP's return code; DSDP's DSDPTerminationReason (its
                               // error code when a call failed)
  Vector y;                    // the variables (size m); meaningful for kSolved / kReducedAccuracy
  double objective = 0.0;      // cᵀy
  // In the sign of cᵀy: CSDP's pobj, dobj; DSDP's -ppobj, -ddobj (dual_objective ≈ objective).
  double primal_objective = 0.0, dual_objective = 0.0;
  bool usable() const {
    return status == SdpStatus::kSolved || status == SdpStatus::kReducedAccuracy;
  }
};

// Evaluates S_b(y) for block b.
Matrix evaluateBlock(const LmiBlock& block, const Vector& y);

// Throws Error(kSize / kNonFinite / kConfig) naming the block and the variable on
// malformed input (Error(kConfig, "sdp") for a backend not built in); solver trouble is
// reported in the status, not thrown.
SdpResult solveSdp(const SdpProblem& problem, const SdpOptions& options = {});

}  // namespace reset_uio
