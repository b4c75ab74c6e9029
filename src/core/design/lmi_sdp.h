#pragma once
// The SDP of one grid point of Theorem 1 (lmi_design.h) and the objectives that choose which
// of its solutions is returned (LmiOptions::objective). The LMIs are feasibility conditions:
// every (P, F, R) inside them is a certified R-UIO, and which one the solver returns decides
// how the observer behaves (doc/design.md, "Which LMI solution"). Variables y = (P, F, R, t),
// trace P = 1 built into P (so every objective compares solutions on the same scale):
//
//   max_margin  max t  s.t.  LMI-stab1 ≤ -tI,  LMI-stab2 ≥ tI,  P ≥ tI            → t*
//   max_sector  min trace F  s.t.  the same LMIs,  t ≥ θ t*         (a second CSDP solve)
//               A more negative F widens the jump set eᵀFe ≤ 0 (a linear proxy of its share
//               of the sphere). Bounded below: the top-left block of LMI-stab2 gives
//               λ_j P + τ_j F ⪰ tI, so trace F ≥ (n t - λ_j)/τ_j.
//   min_jump    min s  s.t.  the same LMIs,  t ≥ θ t*,  [[sI, (PM - RC)ᵀ], [PM - RC, I]] ⪰ 0
//               i.e. ‖PH‖₂² ≤ s (Schur complement; PH = PM - RC is linear in P and R).
//               Bounded below: (PM - RC)Π = PMΠ with Π = I - C⁺C, so ‖PH‖₂ ≥ ‖PMΠ‖₂, with
//               equality at R = PMC⁺, H = MΠ: the jump that cancels the measured part of e
//               (H = I + (I - A_R)EC is the identity on ker C whatever A_R is).
//
// θ = LmiOptions::objective_theta (default 0.1) keeps a tenth of the best margin, so the
// double-precision re-check (theorem1Margins, certificationIssue) still has room and stays
// the certificate of every objective. The second solve is skipped, and the max-margin
// solution kept (objective_applied = false), when θ t* ≤ lmi/margin (t* ≤ margin: the point
// is infeasible anyway) or when CSDP returns no usable second solution.
#include <vector>

#include "reset_uio/core/design/lmi_design.h"
#include "reset_uio/core/numerics/sdp.h"

namespace reset_uio {

// Variable layout: P (trace-free part, n(n+1)/2 - 1), F (n(n+1)/2), R (n·p), t.
struct Theorem1Layout {
  long n = 0, p = 0;
  long nP() const { return n * (n + 1) / 2 - 1; }
  long nF() const { return n * (n + 1) / 2; }
  long nR() const { return n * p; }
  long offF() const { return nP(); }
  long offR() const { return nP() + nF(); }
  long t() const { return nP() + nF() + nR(); }
  long size() const { return t() + 1; }
};
inline Theorem1Layout theorem1Layout(const Theorem1Data& d) { return {d.N.rows(), d.C.rows()}; }

// P = I/n + Σ y_k B_k with trace B_k = 0 (so trace P = 1): diagonal e_i e_iᵀ - e_n e_nᵀ,
// then the off-diagonal pairs.
std::vector<Matrix> traceFreeBasis(long n);
// F = Σ y_k S_k: e_i e_iᵀ on the diagonal, e_i e_jᵀ + e_j e_iᵀ off it (row by row).
std::vector<Matrix> symmetricBasis(long n);

// The max-margin SDP of the point (the first solve of every objective).
SdpProblem maxMarginProblem(const Theorem1Data& d, const LmiGridPoint& point);

struct Theorem1Sdp {
  SdpStatus status = SdpStatus::kFailed;
  Vector y;                        // the returned solution in Theorem1Layout (size() entries)
  double t_max = 0.0;              // t* of the max-margin solve
  bool objective_applied = false;  // y is the objective's solution, not the max-margin one
};

// The quantity the objective optimises, recomputed from the solution's matrices (not the
// SDP's variables): max_margin → margins.min() (the re-checked t), max_sector → trace F,
// min_jump → ‖PH‖₂. 0 for a solution without matrices.
double lmiObjectiveValue(LmiObjective objective, const LmiSolution& solution);

// Both solves of one point; solver trouble is in the status, malformed data throws (sdp.h).
Theorem1Sdp solveTheorem1Sdp(const Theorem1Data& d, const LmiGridPoint& point, const LmiOptions& options);

}  // namespace reset_uio
