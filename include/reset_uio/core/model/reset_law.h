#pragma once
// The four reset laws of (reset-laws), written for N_v vertex trajectories e_vi(t) with
// s_i = e_viᵀ F e_vi and the n×N_v matrix E_v = [e_v1 … e_vNv]:
//   1. max_i s_i < 0                        (the law with the stability proof, Theorem 3)
//   2. Σ_i s_i < 0                          (unproven relaxation)
//   3. max_i s_i < ‖E_v‖₂ e^{-t}            (unproven relaxation; t since the start)
//   4. Σ_i s_i < ‖E_v‖₂ before the first reset, Σ_i s_i < 0 after it (unproven)
// ‖·‖₂ is the spectral norm. A law's condition is written lhs < rhs.
#include <string>

#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

enum class ResetLaw { kMax = 1, kSum = 2, kMaxNormDecay = 3, kSumNormFirst = 4 };
constexpr int kFirstResetLaw = 1, kLastResetLaw = 4;  // the law numbers of (reset-laws)

struct LawValue {
  double lhs = 0.0, rhs = 0.0;
  bool holds() const { return lhs < rhs; }
};

// s: per-vertex sector values; vertices: n×N_v; t: seconds since the start;
// resets_so_far: k - 1 (law 4 switches after the first reset).
LawValue evaluateLaw(ResetLaw law, const Vector& s, const Matrix& vertices, double t,
                     int resets_so_far);

// 1..4, else Error(kConfig, field) (the YAML key or option that gave the number).
ResetLaw resetLawFromInt(int law, const std::string& field = "law");
std::string describe(ResetLaw law);          // "1: max_i s_i < 0 (proven)" …
bool isProven(ResetLaw law);                 // only law 1

}  // namespace reset_uio
