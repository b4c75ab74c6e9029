#include "reset_uio/core/numerics/sdp.h"

#include <mutex>

#include "reset_uio/core/common/errors.h"
#include "core/numerics/sdp_backend.h"

// Which backends are built: CMake's RESET_UIO_SDP (cmake/external.cmake) defines these.
#if !defined(RUIO_HAVE_CSDP) && !defined(RUIO_HAVE_DSDP)
#error "reset_uio: no SDP backend (define RUIO_HAVE_CSDP and/or RUIO_HAVE_DSDP: CMake RESET_UIO_SDP)"
#endif

namespace reset_uio {

const char* toString(SdpStatus status) {
  switch (status) {
    case SdpStatus::kSolved: return "solved";
    case SdpStatus::kReducedAccuracy: return "solved with reduced accuracy";
    case SdpStatus::kUnbounded: return "unbounded";
    case SdpStatus::kInfeasible: return "infeasible";
    case SdpStatus::kFailed: return "solver failure";
  }
  return "unknown";
}

// ---------------------------------------------------------------------------------------
// The backends

const char* toString(SdpBackend backend) {
  switch (backend) {
    case SdpBackend::kCsdp: return "csdp";
    case SdpBackend::kDsdp: return "dsdp";
  }
  return "?";
}

bool sdpBackendBuilt(SdpBackend backend) {
  switch (backend) {
#ifdef RUIO_HAVE_CSDP
    case SdpBackend::kCsdp: return true;
#endif
#ifdef RUIO_HAVE_DSDP
    case SdpBackend::kDsdp: return true;
#endif
    default: return false;
  }
}

std::vector<SdpBackend> builtSdpBackends() {
  std::vector<SdpBackend> built;
  for (SdpBackend b : {SdpBackend::kCsdp, SdpBackend::kDsdp})
    if (sdpBackendBuilt(b)) built.push_back(b);
  return built;
}

SdpBackend defaultSdpBackend() { return builtSdpBackends().front(); }

SdpBackend sdpBackendFromString(const std::string& name, const std::string& field) {
  std::string built;
  for (SdpBackend b : builtSdpBackends()) built += (built.empty() ? "" : ", ") + std::string(toString(b));
  for (SdpBackend b : {SdpBackend::kCsdp, SdpBackend::kDsdp}) {
    if (name != toString(b)) continue;
    if (sdpBackendBuilt(b)) return b;
    throw Error(ErrorKind::kConfig, field, "SDP backend '" + name + "' is not built in (built: " + built +
                "; configure with -DRESET_UIO_SDP=" + name + " or both, doc/install.md)");
  }
  throw Error(ErrorKind::kConfig, field, "unknown SDP backend '" + name + "' (expected csdp or dsdp; built: " +
              built + ")");
}

// ---------------------------------------------------------------------------------------
// Input checks and the problem's reduction to the variables in use

Matrix evaluateBlock(const LmiBlock& block, const Vector& y) {
  Matrix S = block.F0;
  for (size_t i = 0; i < block.F.size(); ++i)
    if (y(static_cast<long>(i)) != 0.0) S += y(static_cast<long>(i)) * block.F[i];
  return S;
}

namespace {

bool isSymmetric(const Matrix& M) {
  const double scale = 1.0 + M.cwiseAbs().maxCoeff();
  return (M - M.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * scale;
}

void validate(const SdpProblem& problem) {
  const long m = problem.cost.size();
  requireFinite(problem.cost, "sdp/cost");
  if (problem.blocks.empty()) throw Error(ErrorKind::kSize, "sdp/blocks", "at least one LMI block is needed");
  for (size_t b = 0; b < problem.blocks.size(); ++b) {
    const LmiBlock& block = problem.blocks[b];
    const std::string name = "sdp/" + (block.name.empty() ? "block " + std::to_string(b + 1) : block.name);
    if (block.F0.rows() < 1 || block.F0.rows() != block.F0.cols())
      throw Error(ErrorKind::kSize, name + "/F0", "must be square and non-empty, got " +
                  std::to_string(block.F0.rows()) + "x" + std::to_string(block.F0.cols()));
    requireFinite(block.F0, name + "/F0");
    if (!isSymmetric(block.F0)) throw Error(ErrorKind::kConfig, name + "/F0", "must be symmetric");
    if (static_cast<long>(block.F.size()) != m)
      throw Error(ErrorKind::kSize, name, "has " + std::to_string(block.F.size()) +
                  " coefficient matrices, the cost has " + std::to_string(m) + " variables");
    for (long i = 0; i < m; ++i) {
      const std::string fname = name + "/F" + std::to_string(i + 1);
      requireShape(block.F[i], block.F0.rows(), block.F0.cols(), fname);
      requireFinite(block.F[i], fname);
      if (!isSymmetric(block.F[i])) throw Error(ErrorKind::kConfig, fname, "must be symmetric");
    }
  }
}

bool isPsd(const Matrix& S) {
  Eigen::SelfAdjointEigenSolver<Matrix> eig(0.5 * (S + S.transpose()), Eigen::EigenvaluesOnly);
  return eig.eigenvalues().minCoeff() >= 0.0;
}

// One mutex for both solvers: each keeps static state (sdp.h).
std::mutex& solverMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

SdpResult solveSdp(const SdpProblem& problem, const SdpOptions& options) {
  if (!sdpBackendBuilt(options.backend)) sdpBackendFromString(toString(options.backend));  // throws, naming sdp
  validate(problem);
  const long m = problem.cost.size();
  SdpResult result;
  result.backend = options.backend;
  result.y = Vector::Zero(m);

  // Variables that appear in no block: CSDP would exit(206) on an empty constraint.
  std::vector<long> active;
  for (long i = 0; i < m; ++i) {
    bool used = false;
    for (const auto& block : problem.blocks) used = used || block.F[i].cwiseAbs().maxCoeff() > 0.0;
    if (used) {
      active.push_back(i);
    } else if (problem.cost(i) != 0.0) {
      result.status = SdpStatus::kUnbounded;
      return result;
    }
  }
  if (active.empty()) {
    bool feasible = true;
    for (const auto& block : problem.blocks) feasible = feasible && isPsd(block.F0);
    result.status = feasible ? SdpStatus::kSolved : SdpStatus::kInfeasible;
    result.solver_code = feasible ? 0 : 2;
    return result;
  }

  {
    std::lock_guard<std::mutex> lock(solverMutex());
#ifdef RUIO_HAVE_CSDP
    if (options.backend == SdpBackend::kCsdp) result = sdp_detail::solveWithCsdp(problem, active, options);
#endif
#ifdef RUIO_HAVE_DSDP
    if (options.backend == SdpBackend::kDsdp) result = sdp_detail::solveWithDsdp(problem, active, options);
#endif
  }
  result.backend = options.backend;
  if (result.usable() && !result.y.allFinite()) result.status = SdpStatus::kFailed;
  result.objective = problem.cost.dot(result.y);
  return result;
}

}  // namespace reset_uio
