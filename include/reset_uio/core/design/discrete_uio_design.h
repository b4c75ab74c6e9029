#pragma once
// Discrete-time C-UIO for sampled data (doc/design.md, "Discrete-time design for sampled
// data"). The plant sampled with u, v held over the period h (exact ZOH, zohDiscretize):
//   x_{k+1} = Φ x_k + Γ_u u_k + Γ_v v_k,   y_k = C x_k + w_k,   cov w_k = R_w = diag(σ_j²),
// and the observer of (UIO-Cond) with (A, B, D) → (Φ, Γ_u, Γ_v), (UIO-Cond_d):
//   z_{k+1} = N z_k + G u_k + L y_k,   x̂_k = z_k - E y_k,
//   E = -Γ_v(CΓ_v)⁺ + Y(I - CΓ_v(CΓ_v)⁺),  M = I + EC (MΓ_v = 0),
//   N = MΦ - KC,  G = MΓ_u,  L = K J - MΦE,  J = I + CE.
// The error ε_k = z_k - M x_k obeys ε_{k+1} = N ε_k + L w_k, e_k = x̂_k - x_k = ε_k - E w_k,
// whatever u and v are; N must be Schur (spectral radius < 1).
//
// The gain K (DiscreteGainSpec::Method, uio_design.h):
//  kLqr         the dual DARE on ((MΦ)ᵀ, Cᵀ, Q, R): X = MΦ X (MΦ)ᵀ - MΦXCᵀ(R + CXCᵀ)⁻¹CX(MΦ)ᵀ + Q,
//               K = MΦ X Cᵀ (R + C X Cᵀ)⁻¹ (the Kalman predictor gain of weights Q, R).
//  kMinVariance min over K of trace cov(e) in steady state at R_w. With A = MΦ,
//               P_ε = N P_ε Nᵀ + L R_w Lᵀ, N = A - KC, L = KJ - AE expands to
//                 P_ε = A P_ε Aᵀ + Q_c - K(CP_εAᵀ + S_cᵀ) - (AP_εCᵀ + S_c)Kᵀ + K(CP_εCᵀ + R_c)Kᵀ,
//                 Q_c = AE R_w Eᵀ Aᵀ,  R_c = J R_w Jᵀ,  S_c = AE R_w Jᵀ,
//               and completing the square in K gives the filter DARE with cross term
//                 P = A P Aᵀ - (APCᵀ + S_c)(CPCᵀ + R_c)⁻¹(APCᵀ + S_c)ᵀ + Q_c,
//                 K = (APCᵀ + S_c)(CPCᵀ + R_c)⁻¹          (MV-gain_d)
//               (solveDare(Aᵀ, Cᵀ, Q_c, R_c, S_c), SLICOT SB02OD). R_c is singular when
//               CΓ_v ≠ 0 (J CΓ_v = 0): the m directions of y that carry v are no
//               information on ε. cov(e) = P_ε + E R_w Eᵀ (w_k is independent of ε_k), and
//               E R_w Eᵀ does not depend on K, so the K of trace P_ε is the K of trace cov(e).
//               K does not change when σ is scaled by a common factor (P scales by its square).
//  kDeadbeat    every eigenvalue of N at 0 (SLICOT SB01BD pole assignment on the dual pair
//               ((MΦ)ᵀ, Cᵀ)): N nilpotent, so noise-free ε_k = N^k ε_0 = 0 from k = n on.
//               Modes of MΦ that C does not see stay where they are (listed in warnings).
//  kOptimal     Y and K together for the transient and the noise (the discrete counterpart of
//               gain_optimizer.h): min over (Y, K) of
//                 J(Y, K) = h·trace X + w·trace cov(e),  X = N X Nᵀ + W₀   (Opt-gain_d)
//               h·trace X = h Σ_k E‖e_k‖² noise-free, the sampled ‖e‖₂² of the start's error
//               (W₀ its moment), cov(e) at R_w (0 without noise_sigma: the transient alone);
//               L-BFGS (Ceres, central differences over the 2np entries) from the minimum-
//               variance (Y, K) (from the given Y, with noise) and from the deadbeat one, the
//               better kept, every iterate with N Schur. Noise-free it finds the fastest
//               start: e_1 = MΦ e_0 for e_0 ∈ ker C whatever K is, so Y alone decides it.
//  kGiven       K as given (n×p).
#include <string>
#include <vector>

#include "reset_uio/core/design/lmi_design.h"
#include "reset_uio/core/design/uio_design.h"

namespace reset_uio {

// R_w = diag(σ_j²) of a noise_sigma of size p or 1 (the same σ on every output).
// Error(kSize / kNonFinite / kConfig, field) if the size is wrong, an entry is not finite
// or not > 0.
Matrix noiseCovariance(const Vector& noise_sigma, int p, const std::string& field = "noise_sigma");

// kMinVariance chooses Y with K: min over Y of trace cov(e) with K = K*(Y) of (MV-gain_d)
// (L-BFGS of Ceres, central-difference gradient), from the given Y and from Y = 0, the better
// kept; Y only acts through its part on (I - CΓ_v(CΓ_v)⁺). A Y may leave (C, MΦ) undetectable
// (an eigenvalue of MΦ on the unit circle that y cannot see): such points are refused, never
// returned. Error(kDetectability, "Y") if neither start has a design.
Matrix minVarianceY(const LinearSystem& sys, double h, const Matrix& Y_start, const Vector& noise_sigma);

// Full design at period h (kMinVariance with choose_Y: at the Y of minVarianceY, recorded in
// the design's Y): validate, sys_d = zohDiscretize(sys, h), E = uioE(sys_d, Y)
// (rank CΓ_v = rank Γ_v, errors name "C*D"/"D" of sys_d), (C, MΦ) detectable in the discrete
// sense (Error kDetectability "(C, M*Phi)"), K by the spec, N Schur (Error kNotHurwitz "N"
// with its spectral radius), then MΓ_v = 0 and LC - MΦ + NM = 0 (verifyCuioIdentities on
// sys_d). N, G, L are the discrete matrices at h. Error(kInput, "h") unless h > 0 finite.
CuioDesign designDiscreteCuio(const LinearSystem& sys, double h, const Matrix& Y,
                              const DiscreteGainSpec& gain);

// (UIO-Cond_d) completed for a given K on the sampled plant sys_d: M, N, G, L.
// Error(kNotHurwitz, "N") if N is not Schur.
CuioDesign discreteCuioFromGain(const LinearSystem& sys_d, const Matrix& Y, const Matrix& E,
                                const Matrix& K);

// The same E, M, K at another period h (sample-time jitter): N(h) = MΦ(h) - KC,
// G(h) = MΓ_u(h), L(h) = KJ - MΦ(h)E. MΓ_v(h) = 0 is NOT implied for h ≠ the design period
// (Γ_v(h) is a different matrix); the residual |MΓ_v(h)|/(|M||Γ_v(h)|) is added to warnings
// when above kCuioIdentityTolerance. Error(kNotHurwitz, "N") if N(h) is not Schur.
CuioDesign discreteCuioAt(const LinearSystem& sys, const CuioDesign& d, double h);

// Theorem 1's data of a discrete design (LMI-stab1_d): N(h_i) at the end points of
// h₀(1 ± jitter) and kJitterLmiInnerPeriods between (h₀ alone without jitter), the periods the
// SDP certifies; design and check use this one set. Errors: jitterPeriods', discreteCuioAt's.
constexpr int kJitterLmiInnerPeriods = 2;
Theorem1Data discreteTheorem1Data(const LinearSystem& sys, const CuioDesign& d, double h0, double jitter);

// The jitter cover of a discrete design's P, F (lmi_design.h's jitterCertificateGap) on
// periods across [h₀(1 - jitter), h₀(1 + jitter)]: the SDP certifies a few of them, the cover
// bounds every period between. Its remainder is linear in the spacing, so the periods double
// from kJitterCoverPeriods up to kJitterCoverMaxPeriods while the margin on them is positive
// and the gaps are not covered (a stiff plant's bound needs a fine grid). jitter = 0: h₀ alone
// (covered when W(h₀) ≻ 0). Errors: discreteCuioAt's.
constexpr int kJitterCoverPeriods = 33;
constexpr int kJitterCoverMaxPeriods = 4097;
JitterCertificate jitterCover(const LinearSystem& sys, const CuioDesign& d, double h0, double jitter,
                              const Matrix& P, const Matrix& F, double lambda_f);

// Steady cov(e) = P_ε + E R_w Eᵀ, P_ε = N P_ε Nᵀ + L R_w Lᵀ (solveDiscreteLyapunov).
// R_w p×p symmetric ≥ 0. Error(kNotHurwitz, "N") if N is not Schur, kSize naming "R_w".
Matrix discreteErrorCovariance(const CuioDesign& d, const Matrix& C, const Matrix& R_w);

}  // namespace reset_uio
