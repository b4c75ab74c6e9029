#pragma once
// The solvers behind solveSdp (sdp.h), one file each (sdp_csdp.cpp, sdp_dsdp.cpp; CMake builds
// those RESET_UIO_SDP selects). Each gets a validated problem and the variables `active`
// (every one appears in some block; the others stay 0), is called with the solver mutex held,
// and sets status, solver_code, y (the problem's size) and the primal/dual objectives.
#include <vector>

#include "reset_uio/core/numerics/sdp.h"

namespace reset_uio::sdp_detail {

SdpResult solveWithCsdp(const SdpProblem& problem, const std::vector<long>& active, const SdpOptions& options);
SdpResult solveWithDsdp(const SdpProblem& problem, const std::vector<long>& active, const SdpOptions& options);

}  // namespace reset_uio::sdp_detail
