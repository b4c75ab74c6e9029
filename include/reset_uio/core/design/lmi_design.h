#pragma once
// Theorem 1 (trm:stab) with τ_f = 1 (the paper's change of variable F̄ = τ_f F):
//   (LMI-stab1)  NᵀP + PN + λ_f P + F < 0
//   (LMI-stab2)  [[λ_j P + τ_j F, (Q - QM + PM)ᵀ], [Q - QM + PM, P]] ≥ 0
//   (LMI-stab3)  HᵀFH + τ_w F > 0            (checked a posteriori, best τ_w reported)
// Q enters only through Q(I - M) = -QEC, so the variable is R = QE (n×p) and
//   Q - QM + PM = PM - RC,  Q = R E⁺,  A_R = P⁻¹Q,  H = A_R - A_R M + M = M - P⁻¹RC.
// Strictness by a margin t (LMI Lab feasp style), maximised on CSDP (sdp.h):
//   max t  s.t.  LMI-stab1 ≤ -tI,  LMI-stab2 ≥ tI,  P ≥ tI,  trace P = 1,
// trace P = 1 being built into the parametrisation of P. A grid point is feasible when
// t > margin and the eigenvalue re-check of the three LMIs in double precision agrees.
// LmiOptions::objective picks another solution of the same LMIs after that solve
// (max_sector: min trace F; min_jump: min ‖PH‖₂; both keeping t ≥ θ t*): lmi_sdp.h.
//
// Discrete flow (sampled data, discrete_uio_design.h; Theorem1Data::N_samples non-empty):
// ε_{k+1} = N_i ε_k over a period h_i, and LMI-stab1 becomes, for every sample i,
//   (LMI-stab1_d)  V_{k+1} ≤ ρ_i V_k - h_i ε_kᵀFε_k,  ρ_i = e^{-λ_f h_i}
//   (λ_f and F keep their 1/s: the sample's share of the continuous V' ≤ -λ_f V - εᵀFε, so a
//   grid and a sector of the continuous design mean the same here and τ_f = h_i),
//   i.e. ρ_i P - h_i F - N_iᵀPN_i ≻ 0, posed by its Schur complement
//   [[ρ_i P - h_i F, N_iᵀP], [P N_i, P]] - tI ⪰ 0,   one block per period, common P and F.
// LMI-stab2 and LMI-stab3 (the jump, algebraic) are unchanged. A larger λ_f is a smaller
// ρ_i, so skip_implied stays exact.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "reset_uio/core/model/linear_system.h"
#include "reset_uio/core/numerics/sdp.h"

namespace reset_uio {

struct LmiGridPoint {
  double lambda_f = 0.0, lambda_j = 0.0, tau_j = 0.0;
};

// The grid of (λ_f, λ_j, τ_j), Cartesian product, λ_f outermost.
struct LmiGrid {
  std::vector<double> lambda_f, lambda_j, tau_j;
  std::vector<LmiGridPoint> points() const;
  size_t size() const { return lambda_f.size() * lambda_j.size() * tau_j.size(); }
};

// λ_f = 0.1 + i, λ_j = 0.1 + 0.1 i, τ_j = 1 + i, i = 0..9 (doc/design.md §2.3; the paper's
// Table feas-sol uses τ_j ∈ {1, 2, 8, 9, 10}).
LmiGrid defaultLmiGrid();

// Which solution of the LMIs the SDP returns (lmi_sdp.h has the equations).
enum class LmiObjective {
  kMaxMargin,  // max t (the default, the only solve)
  kMaxSector,  // then min trace F at t ≥ θ t*: the widest jump set eᵀFe ≤ 0
  kMinJump     // then min ‖PH‖₂ at t ≥ θ t*: the smallest jump, towards H = MΠ_ker C
};
const char* toString(LmiObjective objective);  // "max_margin", "max_sector", "min_jump"
// Error(kConfig, field) naming the bad value and the accepted ones.
LmiObjective lmiObjectiveFromString(const std::string& name, const std::string& field = "lmi/objective");

struct LmiOptions {
  double margin = 1e-6;        // feasible when the SDP margin t exceeds this
  LmiObjective objective = LmiObjective::kMaxMargin;
  double objective_theta = 0.1;  // max_sector / min_jump keep t ≥ θ t*, 0 < θ < 1
  int sector_samples = 20000;  // unit-sphere samples for the sector size
  std::uint64_t sector_seed = 12345;
  int jobs = 1;                // > 1: the grid is split over that many processes (fork)
  // Skip the SDP where infeasibility is implied: the best t is non-increasing in λ_f
  // (λ_f P, P > 0, only tightens LMI-stab1), so once (λ_f, λ_j, τ_j) fails, every larger
  // λ_f with the same (λ_j, τ_j) fails too. Exact, not a heuristic; off = solve every point.
  bool skip_implied = true;
  SdpOptions sdp;
  void validate() const;       // Error(kConfig, "lmi/..." or "jobs") naming the option
};

// The plant file's `lmi:` section (parseLmiSection, design_options_io.h).
struct LmiSection {
  LmiGrid grid;
  LmiOptions options;
};

// (LMI-stab3): the τ_w > 0 that maximises λ_min(HᵀFH + τ_w F) (concave in τ_w).
// Verdict with tol = 1e-6·‖F‖₂·max(1, ‖H‖₂²): holds (λ_min > tol), marginal
// (|λ_min| ≤ tol: true only up to rounding; happens when H is nearly singular and the jump
// sends the near-null direction of H to ≈ 0, the sector's vertex), fails (λ_min < -tol).
struct Stab3Result {
  bool holds = false;
  bool marginal = false;
  double tau_w = 0.0;
  double lambda_min = 0.0;
  double tolerance = 0.0;
  bool acceptable() const { return holds || marginal; }
  const char* verdict() const { return holds ? "holds" : marginal ? "marginal" : "fails"; }
};
Stab3Result bestStab3(const Matrix& H, const Matrix& F);

// Share of the unit sphere with eᵀFe ≤ 0 (the jump sector), by uniform sampling.
double sectorShare(const Matrix& F, int samples, std::uint64_t seed);

// F is neither positive nor negative semidefinite (Remark after Table feas-sol).
bool isIndefinite(const Matrix& F);

// Eigenvalue margins of Theorem 1 at given P, F, H (so Q - QM + PM = PH):
//   lmi1 = -λ_max(NᵀP + PN + λ_f P + F), lmi2 = λ_min(LMI-stab2), p = λ_min(P);
// all three > 0 is Theorem 1 in double precision (LMI-stab2 strictly).
// p_ratio = λ_min(P)/λ_max(P): below kMinPConditionRatio P is numerically singular, the
// margins are at rounding level relative to ‖P‖ and V(e) = eᵀPe certifies nothing.
struct Theorem1Margins {
  double lmi1 = 0.0, lmi2 = 0.0, p = 0.0;
  double p_ratio = 0.0;
  double min() const { return std::min(lmi1, std::min(lmi2, p)); }
};
Theorem1Margins theorem1Margins(const Matrix& N, const Matrix& P, const Matrix& F,
                                const Matrix& H, const LmiGridPoint& point);
// The discrete flow (LMI-stab1_d): lmi1 = min_i λ_min(ρ_i P - h_i F - N_iᵀPN_i), ρ_i = e^{-λ_f h_i};
// lmi2 and p as above. N_samples and periods of equal size ≥ 1.
Theorem1Margins theorem1MarginsDiscrete(const std::vector<Matrix>& N_samples,
                                        const std::vector<double>& periods, const Matrix& P,
                                        const Matrix& F, const Matrix& H, const LmiGridPoint& point);

constexpr double kMinPConditionRatio = 1e-8;
// Why a solution with SDP margin t and re-checked margins m is not a certificate of
// Theorem 1 at the given lmi margin: "" when it is, else the first reason (t ≤ margin,
// LMI-stab1/LMI-stab2/P margin ≤ 0, or P nearly singular, with the numbers).
std::string certificationIssue(const Theorem1Margins& m, double t, double margin);

struct LmiSolution {
  LmiGridPoint point;
  SdpStatus status = SdpStatus::kFailed;
  double t = 0.0;               // the SDP margin of the returned solution
  LmiObjective objective = LmiObjective::kMaxMargin;
  double t_max = 0.0;           // t* of the max-margin solve (= t for max_margin)
  bool objective_applied = false;  // the objective's second solve was used (lmi_sdp.h)
  double objective_value = 0.0;    // lmiObjectiveValue(objective, *this), from the matrices
  Theorem1Margins margins;      // the double-precision re-check
  bool feasible = false;        // t > margin, margins.min() > 0, P not nearly singular
  std::string reason;           // why not feasible (certificationIssue), "" when feasible
  bool implied = false;         // not solved: infeasible because a smaller λ_f failed; t = its t
  Matrix P, F, R, Q, A_R, H;    // empty unless the SDP returned a usable solution
  bool f_indefinite = false;
  Stab3Result stab3;
  double sector_share = 0.0;
};

// The matrices of the C-UIO the LMIs need (uio_design.h): N, M, E and C.
// Discrete flow: N_samples[i] = N(h_i) = MΦ(h_i) - KC at periods[i] (discreteCuioAt), and
// N the nominal discrete N (one of them); empty N_samples = the continuous Theorem 1.
struct Theorem1Data {
  Matrix N, M, E, C;
  std::vector<Matrix> N_samples{};
  std::vector<double> periods{};  // seconds, > 0, one per N_samples entry
  bool discrete() const { return !N_samples.empty() || !periods.empty(); }
  // Shapes, finite, E full column rank (for Q = R E⁺); N Hurwitz (continuous) or N and every
  // N_i Schur and h_i > 0 (discrete), errors naming "N", "N_samples[i]" or "periods[i]".
  void validate() const;
};

// Theorem 1's margins of a solution on the data's flow (continuous or discrete).
Theorem1Margins theorem1Margins(const Theorem1Data& data, const Matrix& P, const Matrix& F,
                                const Matrix& H, const LmiGridPoint& point);

// Sample-time jitter: the periods h(1 - jitter), h(1 + jitter) and `inner` equally spaced
// points between them, ascending. Error(kConfig, "jitter"/"inner"/"h") unless h > 0,
// 0 ≤ jitter < 1, inner ≥ 0 (jitter = 0: the single period h).
std::vector<double> jitterPeriods(double h, double jitter, int inner);

// Does the common-P certificate on the grid periods cover every h in [h_min, h_max]?
// W(h) = ρ(h)P - hF - N(h)ᵀPN(h), N(h) = MΦ(h) - KC. Every h of a gap [h_a, h_b] between
// consecutive grid periods is within δ = (h_b - h_a)/2 of one end, say h_a:
// ‖Φ(h) - Φ(h_a)‖₂ ≤ ‖A‖e^{‖A‖h_max}δ, so
//   ‖N(h) - N(h_a)‖₂ ≤ Δ := ‖M‖‖A‖e^{‖A‖h_max}δ,
//   |ρ(h) - ρ(h_a)| ≤ λ_f e^{-λ_f h_a} δ,
//   W(h) ⪰ W(h_a) - (2‖PN(h_a)‖Δ + ‖P‖Δ² + |ρ(h) - ρ(h_a)|‖P‖ + |h - h_a|‖F‖) I.
// covered ⇔ on every gap, λ_min(W) at each end exceeds its remainder.
struct JitterCertificate {
  bool covered = false;
  double grid_margin = 0.0;      // min over the grid periods of λ_min(W(h_i))
  double remainder_bound = 0.0;  // max over the gaps of the remainder above
  double worst_gap = 0.0;        // min over the gaps of (margin at its better end - remainder)
  int periods = 0;               // how many periods the bound used (jitterCover sets it)
};
// A (continuous plant matrix), M, N_samples[i] = N(periods[i]) on the periods ascending.
JitterCertificate jitterCertificateGap(const Matrix& A, const Matrix& M,
                                       const std::vector<Matrix>& N_samples,
                                       const std::vector<double>& periods, const Matrix& P,
                                       const Matrix& F, double lambda_f);

// One grid point. Throws only on malformed data; an infeasible point is a result.
LmiSolution solveTheorem1(const Theorem1Data& data, const LmiGridPoint& point,
                          const LmiOptions& options = {});

// Every grid point, in grid order. progress(done, total) is called from the calling
// thread. With options.jobs > 1 the λ_f chains run in forked worker processes
// (fork_pool.h: CSDP is not thread-safe); results are identical to jobs = 1 up to the last
// bits: CSDP's iterates (OpenMP, ATLAS BLAS) can round differently with the process's memory
// layout, seen at one of the 1000 default-grid points as t differing by 7e-15 between runs
// whose only difference was the length of the -o argument. A point whose
// solve throws, or that a dead worker never delivered, is solved again here; one that
// still throws is a failed point (status kFailed), never an exception.
using GridProgress = std::function<void(size_t done, size_t total)>;
std::vector<LmiSolution> solveGrid(const Theorem1Data& data, const LmiGrid& grid,
                                   const LmiOptions& options = {},
                                   const GridProgress& progress = {});

}  // namespace reset_uio
