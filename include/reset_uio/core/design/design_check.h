#pragma once
// The re-verification of an observer file that `ruio_design check` prints and that
// reset_uio_node runs at start-up (one function, so both refuse the same files): the C-UIO
// of (UIO-Cond) — N = MA - KC Hurwitz, MD = 0, LC - MA + NM = 0 — and Theorem 1 at the
// file's lambda_f, lambda_j, tau_j — P > 0 and well conditioned, (LMI-stab1), (LMI-stab2)
// with Q = P A_R, F indefinite, (LMI-stab3) with the best tau_w — and that the observer's
// jump (R-Obs) gives e+ = H e with H = A_R - A_R M + M. Eigenvalues in double precision;
// no SDP solve, a few microseconds for the paper example.
// A discrete design (domain: discrete) is checked in its own time: N Schur, N = MΦ - KC,
// MΓ_v = 0 and LC - MΦ + NM = 0 on the plant sampled at 1/sample_rate (UIO-Cond_d),
// (LMI-stab1_d) at the certified periods of ± sample_jitter and, with jitter, the gap bound
// between them (jitter_gaps, lmi_design.h's jitterCertificateGap).
#include <string>
#include <vector>

#include "reset_uio/core/observer/observer_config.h"

namespace reset_uio {

struct DesignCheck {
  std::string name;    // "N_hurwitz", "error_identity", "F_indefinite", ... (stable: tools parse --json)
  bool ok = false;
  double value = 0.0;  // the margin or residual tested
  std::string detail;  // what must hold
};

// Every check, in the order `ruio_design check` prints them; never throws on a loaded config.
std::vector<DesignCheck> checkObserverDesign(const ObserverConfig& config);

// The failing checks only, "name = value (detail)" joined by "; " — empty when all hold.
std::string failedChecks(const std::vector<DesignCheck>& checks);

}  // namespace reset_uio
