#include "core/design/lmi_sdp.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

// ---------------------------------------------------------------------------------------
// The objective's name

const char* toString(LmiObjective objective) {
  switch (objective) {
    case LmiObjective::kMaxMargin: return "max_margin";
    case LmiObjective::kMaxSector: return "max_sector";
    case LmiObjective::kMinJump: return "min_jump";
  }
  return "?";
}

LmiObjective lmiObjectiveFromString(const std::string& name, const std::string& field) {
  for (LmiObjective o : {LmiObjective::kMaxMargin, LmiObjective::kMaxSector, LmiObjective::kMinJump})
    if (name == toString(o)) return o;
  throw Error(ErrorKind::kConfig, field,
              "unknown objective '" + name + "' (expected max_margin, max_sector or min_jump)");
}

double lmiObjectiveValue(LmiObjective objective, const LmiSolution& s) {
  if (s.P.size() == 0) return 0.0;
  switch (objective) {
    case LmiObjective::kMaxMargin: return s.margins.min();
    case LmiObjective::kMaxSector: return s.F.trace();
    case LmiObjective::kMinJump: return (s.P * s.H).operatorNorm();
  }
  return 0.0;
}

// ---------------------------------------------------------------------------------------
// The max-margin SDP

std::vector<Matrix> traceFreeBasis(long n) {
  std::vector<Matrix> basis;
  for (long i = 0; i + 1 < n; ++i) {
    Matrix B = Matrix::Zero(n, n);
    B(i, i) = 1.0;
    B(n - 1, n - 1) = -1.0;
    basis.push_back(B);
  }
  for (long i = 0; i < n; ++i)
    for (long j = i + 1; j < n; ++j) {
      Matrix B = Matrix::Zero(n, n);
      B(i, j) = B(j, i) = 1.0;
      basis.push_back(B);
    }
  return basis;
}

std::vector<Matrix> symmetricBasis(long n) {
  std::vector<Matrix> basis;
  for (long i = 0; i < n; ++i)
    for (long j = i; j < n; ++j) {
      Matrix B = Matrix::Zero(n, n);
      B(i, j) = B(j, i) = 1.0;
      basis.push_back(B);
    }
  return basis;
}

namespace {
Matrix sym(const Matrix& A) { return 0.5 * (A + A.transpose()); }
}  // namespace

namespace {

// (LMI-stab1_d) of sample i with margin: [[ρ_i P - h_i F, N_iᵀP], [P N_i, P]] - tI ⪰ 0,
// ρ_i = e^{-λ_f h_i}: V_{k+1} ≤ ρ_i V_k - h_i εᵀFε by the Schur complement (P ≻ 0).
LmiBlock discreteFlowBlock(const Theorem1Data& d, const LmiGridPoint& pt, size_t i) {
  const Theorem1Layout L = theorem1Layout(d);
  const long n = L.n, m = L.size();
  const Matrix& N = d.N_samples[i];
  const double rho = std::exp(-pt.lambda_f * d.periods[i]);  // ρ_i = e^{-λ_f h_i}
  auto flowP = [&](const Matrix& P) -> Matrix {
    Matrix S(2 * n, 2 * n);
    const Matrix PN = P * N;
    S << rho * P, PN.transpose(), PN, P;
    return sym(S);
  };
  const auto P_basis = traceFreeBasis(n), S_basis = symmetricBasis(n);
  const Matrix I = Matrix::Identity(n, n);
  LmiBlock b{"LMI-stab1_d[" + std::to_string(i) + "]", flowP(I / n),
             std::vector<Matrix>(m, Matrix::Zero(2 * n, 2 * n))};
  for (long k = 0; k < L.nP(); ++k) b.F[k] = flowP(P_basis[k]);
  for (long k = 0; k < L.nF(); ++k) b.F[L.offF() + k].topLeftCorner(n, n) = -d.periods[i] * S_basis[k];
  b.F[L.t()] = -Matrix::Identity(2 * n, 2 * n);
  return b;
}

}  // namespace

SdpProblem maxMarginProblem(const Theorem1Data& d, const LmiGridPoint& pt) {
  const Theorem1Layout L = theorem1Layout(d);
  const long n = L.n, m = L.size();
  const Matrix I = Matrix::Identity(n, n), I2 = Matrix::Identity(2 * n, 2 * n);
  const Matrix Z = Matrix::Zero(n, n), Z2 = Matrix::Zero(2 * n, 2 * n);
  const auto P_basis = traceFreeBasis(n), S_basis = symmetricBasis(n);

  // Block 1, (LMI-stab1) with margin: -(NᵀP + PN + λ_f P + F) - tI ⪰ 0.
  // Block 2, (LMI-stab2) with margin: [[λ_j P + τ_j F, (PM - RC)ᵀ], [PM - RC, P]] - tI ⪰ 0.
  // Block 3: P - tI ⪰ 0.
  // Discrete data: block 1 is replaced by one (LMI-stab1_d) block per period.
  auto lmi1P = [&](const Matrix& P) -> Matrix {
    return sym(-(d.N.transpose() * P + P * d.N + pt.lambda_f * P));
  };
  auto lmi2P = [&](const Matrix& P) -> Matrix {
    Matrix S(2 * n, 2 * n);
    const Matrix PM = P * d.M;
    S << pt.lambda_j * P, PM.transpose(), PM, P;
    return sym(S);
  };
  SdpProblem prob;
  prob.cost = Vector::Zero(m);
  prob.cost(L.t()) = -1.0;  // maximise t
  LmiBlock b1{"LMI-stab1", lmi1P(I / n), std::vector<Matrix>(m, Z)};
  LmiBlock b2{"LMI-stab2", lmi2P(I / n), std::vector<Matrix>(m, Z2)};
  LmiBlock b3{"P>0", I / n, std::vector<Matrix>(m, Z)};
  for (long k = 0; k < L.nP(); ++k) {
    b1.F[k] = lmi1P(P_basis[k]);
    b2.F[k] = lmi2P(P_basis[k]);
    b3.F[k] = P_basis[k];
  }
  for (long k = 0; k < L.nF(); ++k) {
    b1.F[L.offF() + k] = -S_basis[k];
    Matrix S = Z2;
    S.topLeftCorner(n, n) = pt.tau_j * S_basis[k];
    b2.F[L.offF() + k] = S;
  }
  for (long i = 0; i < n; ++i)
    for (long j = 0; j < L.p; ++j) {
      Matrix G = Matrix::Zero(n, L.p);
      G(i, j) = 1.0;
      const Matrix GC = -G * d.C;  // the R part of PM - RC
      Matrix S = Z2;
      S.bottomLeftCorner(n, n) = GC;
      S.topRightCorner(n, n) = GC.transpose();
      b2.F[L.offR() + i * L.p + j] = S;
    }
  b1.F[L.t()] = -I;
  b2.F[L.t()] = -I2;
  b3.F[L.t()] = -I;
  if (!d.discrete()) {
    prob.blocks = {b1, b2, b3};
    return prob;
  }
  for (size_t i = 0; i < d.N_samples.size(); ++i) prob.blocks.push_back(discreteFlowBlock(d, pt, i));
  prob.blocks.push_back(b2);
  prob.blocks.push_back(b3);
  return prob;
}

// ---------------------------------------------------------------------------------------
// The second solve of max_sector and min_jump (lmi_sdp.h)

namespace {

// `extra` more variables after t, in no block yet (cost 0).
void addVariables(SdpProblem& prob, long extra) {
  const long m = prob.cost.size();
  prob.cost.conservativeResize(m + extra);
  prob.cost.tail(extra).setZero();
  for (LmiBlock& b : prob.blocks) b.F.resize(m + extra, Matrix::Zero(b.F0.rows(), b.F0.cols()));
}

// t ≥ t_min, a 1×1 block.
LmiBlock marginFloor(long m, long t_index, double t_min) {
  LmiBlock b{"t >= theta t*", Matrix::Constant(1, 1, -t_min), std::vector<Matrix>(m, Matrix::Zero(1, 1))};
  b.F[t_index](0, 0) = 1.0;
  return b;
}

// [[sI, (PM - RC)ᵀ], [PM - RC, I]] ⪰ 0, i.e. ‖PM - RC‖₂² ≤ s. The off-diagonal blocks of
// LMI-stab2 are exactly PM - RC (their P and R terms), so they are copied from it.
LmiBlock jumpNormBlock(const LmiBlock& stab2, long n, long s_index) {
  auto offDiagonal = [n](Matrix S) {
    S.topLeftCorner(n, n).setZero();
    S.bottomRightCorner(n, n).setZero();
    return S;
  };
  LmiBlock b{"||PH||^2 <= s", offDiagonal(stab2.F0), {}};
  b.F0.bottomRightCorner(n, n).setIdentity();
  for (const Matrix& Fk : stab2.F) b.F.push_back(offDiagonal(Fk));
  b.F[s_index].topLeftCorner(n, n).setIdentity();
  return b;
}

SdpProblem objectiveProblem(const Theorem1Data& d, const LmiGridPoint& pt, LmiObjective objective,
                            double t_min) {
  const Theorem1Layout L = theorem1Layout(d);
  SdpProblem prob = maxMarginProblem(d, pt);  // blocks LMI-stab1, LMI-stab2, P>0
  prob.cost.setZero();
  if (objective == LmiObjective::kMaxSector) {
    const std::vector<Matrix> S = symmetricBasis(L.n);
    for (long k = 0; k < L.nF(); ++k) prob.cost(L.offF() + k) = S[k].trace();  // trace F
  } else {  // kMinJump: min s
    addVariables(prob, 1);
    const auto stab2 = std::find_if(prob.blocks.begin(), prob.blocks.end(),
                                    [](const LmiBlock& b) { return b.name == "LMI-stab2"; });
    const LmiBlock jump = jumpNormBlock(*stab2, L.n, L.size());
    prob.blocks.push_back(jump);
    prob.cost(L.size()) = 1.0;
  }
  prob.blocks.push_back(marginFloor(prob.cost.size(), L.t(), t_min));
  return prob;
}

}  // namespace

Theorem1Sdp solveTheorem1Sdp(const Theorem1Data& d, const LmiGridPoint& pt, const LmiOptions& o) {
  const Theorem1Layout L = theorem1Layout(d);
  const SdpResult first = solveSdp(maxMarginProblem(d, pt), o.sdp);
  Theorem1Sdp out{first.status, first.y, 0.0, false};
  if (!first.usable() || first.y.size() != L.size()) return out;
  out.t_max = first.y(L.t());
  const double t_min = o.objective_theta * out.t_max;
  if (o.objective == LmiObjective::kMaxMargin || !(t_min > o.margin)) return out;
  const SdpResult second = solveSdp(objectiveProblem(d, pt, o.objective, t_min), o.sdp);
  if (!second.usable() || second.y.size() < L.size()) return out;  // the max-margin one is kept
  out.status = second.status;
  out.y = second.y.head(L.size());
  out.objective_applied = true;
  return out;
}

}  // namespace reset_uio
