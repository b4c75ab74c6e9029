// DSDP behind solveSdp (sdp.h): DSDP's (D) max bᵀy s.t. C - Σ_i y_i A_i ⪰ 0 with b = -c,
// C = F0, A_i = -F_i, one block of DSDP's SDP cone per LMI block; its verdict (solution type
// after DSDPComputeX, stop reason) mapped to SdpStatus.
#include <dsdp/dsdp5.h>

#include "reset_uio/core/common/errors.h"
#include "core/numerics/sdp_backend.h"

namespace reset_uio::sdp_detail {
namespace {

// One data matrix in DSDP's packed lower triangle ((i, j), i ≥ j, at i(i+1)/2 + j). DSDP
// keeps pointers to these arrays and copies nothing: they must outlive the solver.
struct PackedMatrix {
  std::vector<int> index;
  std::vector<double> value;
};

PackedMatrix packLower(const Matrix& M, double sign) {
  PackedMatrix p;
  for (long i = 0; i < M.rows(); ++i)
    for (long j = 0; j <= i; ++j)
      if (M(j, i) != 0.0) {  // the upper triangle, as for CSDP: exactly symmetric
        p.index.push_back(static_cast<int>(i * (i + 1) / 2 + j));
        p.value.push_back(sign * M(j, i));
      }
  return p;
}

// DSDP's solver object and its data, released whatever happens (the destructor's body, so
// DSDPDestroy, runs before the data's arrays go).
struct DsdpSolver {
  std::vector<PackedMatrix> data;
  DSDP dsdp = nullptr;
  ~DsdpSolver() {
    if (dsdp) DSDPDestroy(dsdp);
  }
};

// y satisfies every block in double precision, up to rounding: λ_min(S_b) ≥ -1e-9 (1 + ‖S_b‖).
bool blocksAccept(const SdpProblem& problem, const Vector& y) {
  for (const LmiBlock& block : problem.blocks) {
    const Matrix S = evaluateBlock(block, y);
    Eigen::SelfAdjointEigenSolver<Matrix> eig(0.5 * (S + S.transpose()), Eigen::EigenvaluesOnly);
    const Vector& lambda = eig.eigenvalues();
    if (lambda.minCoeff() < -1e-9 * (1.0 + lambda.cwiseAbs().maxCoeff())) return false;
  }
  return true;
}

// DSDP's verdict in CSDP's terms (sdp.h, SdpStatus).
SdpStatus verdict(DSDPSolutionType type, DSDPTerminationReason reason, bool y_accepted) {
  if (type == DSDP_INFEASIBLE) return SdpStatus::kInfeasible;
  if (type == DSDP_UNBOUNDED) return SdpStatus::kUnbounded;
  if (reason == DSDP_CONVERGED && type == DSDP_PDFEASIBLE) return SdpStatus::kSolved;
  return y_accepted ? SdpStatus::kReducedAccuracy : SdpStatus::kFailed;
}

// Sets up and runs DSDP; a non-zero DSDP error code is returned (the result then says kFailed).
int runDsdp(DsdpSolver& s, const SdpProblem& problem, const std::vector<long>& active, const SdpOptions& o,
            SdpResult& result) {
  const int k = static_cast<int>(active.size()), nblocks = static_cast<int>(problem.blocks.size());
  int info = DSDPCreate(k, &s.dsdp);
  if (info) return info;
  SDPCone cone = nullptr;
  if ((info = DSDPCreateSDPCone(s.dsdp, nblocks, &cone))) return info;
  for (int c = 1; c <= k; ++c)
    if ((info = DSDPSetDualObjective(s.dsdp, c, -problem.cost(active[c - 1])))) return info;  // b = -c
  s.data.reserve(static_cast<size_t>(nblocks) * (k + 1));
  for (int b = 0; b < nblocks; ++b) {
    const LmiBlock& block = problem.blocks[b];
    const int size = static_cast<int>(block.F0.rows());
    if ((info = SDPConeSetBlockSize(cone, b, size))) return info;
    for (int c = 0; c <= k; ++c) {  // variable 0 is C = F0, variable c is A_c = -F_active[c-1]
      s.data.push_back(c == 0 ? packLower(block.F0, 1.0) : packLower(block.F[active[c - 1]], -1.0));
      const PackedMatrix& d = s.data.back();
      if (d.index.empty()) continue;
      if ((info = SDPConeSetASparseVecMat(cone, b, c, size, 1.0, 0, d.index.data(), d.value.data(),
                                          static_cast<int>(d.index.size()))))
        return info;
    }
  }
  if ((info = DSDPSetGapTolerance(s.dsdp, o.dsdp_gaptol))) return info;
  if ((info = DSDPSetMaxIts(s.dsdp, o.dsdp_maxit))) return info;
  if ((info = DSDPSetStandardMonitor(s.dsdp, 0))) return info;  // silent
  if ((info = DSDPSetup(s.dsdp))) return info;
  if ((info = DSDPSolve(s.dsdp))) return info;
  if ((info = DSDPComputeX(s.dsdp))) return info;  // decides the solution type

  DSDPTerminationReason reason = CONTINUE_ITERATING;
  DSDPSolutionType type = DSDP_PDUNKNOWN;
  std::vector<double> y(static_cast<size_t>(k));
  double ppobj = 0.0, ddobj = 0.0;
  if ((info = DSDPStopReason(s.dsdp, &reason)) || (info = DSDPGetSolutionType(s.dsdp, &type)) ||
      (info = DSDPGetY(s.dsdp, y.data(), k)) || (info = DSDPGetPPObjective(s.dsdp, &ppobj)) ||
      (info = DSDPGetDDObjective(s.dsdp, &ddobj)))
    return info;
  Vector full = Vector::Zero(problem.cost.size());
  for (int c = 1; c <= k; ++c) full(active[c - 1]) = y[c - 1];
  const bool accepted = full.allFinite() && blocksAccept(problem, full);
  result.solver_code = static_cast<int>(reason);
  result.status = verdict(type, reason, accepted);
  result.primal_objective = -ppobj;  // in the sign of cᵀy
  result.dual_objective = -ddobj;
  if (result.usable()) result.y = full;
  return 0;
}

}  // namespace

SdpResult solveWithDsdp(const SdpProblem& problem, const std::vector<long>& active, const SdpOptions& options) {
  SdpResult result;
  result.y = Vector::Zero(problem.cost.size());
  DsdpSolver solver;
  const int info = runDsdp(solver, problem, active, options, result);
  if (info != 0) {
    result.status = SdpStatus::kFailed;
    result.solver_code = info;
    result.y.setZero();
  }
  return result;
}

}  // namespace reset_uio::sdp_detail
