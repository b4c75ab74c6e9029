#pragma once
// Everything the R-UIO needs at run time, as `ruio_design` writes it to observer.yaml:
// the plant (general-sys), the C-UIO of (UIO-Cond), and the Theorem 1 design (P, F, A_R
// with the grid point λ_f, λ_j, τ_j). H follows from A_R and M (error-dynamic).
#include <map>
#include <string>

#include "reset_uio/core/model/cuio_design.h"

namespace reset_uio {

struct ResetDesign {
  Matrix P, F, A_R;
  double lambda_f = 0.0, lambda_j = 0.0, tau_j = 0.0;
  double margin = 0.0;  // SDP margin t at the chosen point (0 if unknown)
};

// Which time the design's N, G, L live in: the paper's continuous flow (C-Obs), or the
// discrete UIO of the plant sampled at `sample_rate` (C-Obs_d, observer_flow.h), whose
// N is Schur and whose resets happen at the sample instants only.
enum class DesignDomain { kContinuous, kDiscrete };
const char* toString(DesignDomain domain);  // "continuous" | "discrete"
// Error(kConfig, field) naming the value and the accepted ones.
DesignDomain designDomainFromString(const std::string& name, const std::string& field = "domain");

struct ObserverConfig {
  DesignDomain domain = DesignDomain::kContinuous;
  LinearSystem plant;
  CuioDesign cuio;
  ResetDesign reset;
  Matrix H;                                  // = jumpMatrixH(A_R, M)
  std::map<std::string, std::string> notes;  // design report summary, free text
  // The sensor the design was made for (top-level keys `sample_rate`, Hz, and `noise_sigma`,
  // std in units of y; 0 = not declared). Loaded into the node's namespace with the file,
  // `noise_sigma` is the node's default noise_sigma (its auto reset floor).
  double sample_rate = 0.0, noise_sigma = 0.0;
  // Discrete designs: the relative sample-time jitter the certificate covers, periods in
  // [h₀(1 - j), h₀(1 + j)] with h₀ = 1 / sample_rate (top-level key `sample_jitter`).
  double sample_jitter = 0.0;
  double period() const { return sample_rate > 0.0 ? 1.0 / sample_rate : 0.0; }  // h₀ (s)

  // Sizes agree with the plant, all finite, P = Pᵀ > 0, F = Fᵀ, N Hurwitz (continuous) or
  // Schur with sample_rate > 0 and 0 ≤ sample_jitter < 0.5 (discrete).
  // Throws Error naming the matrix.
  void validate() const;
};

// The error's slowest decay rate α < 0 (1/s), in either domain: max Re λ(N) (continuous),
// ln ρ(N) / h₀ (discrete, ρ the spectral radius): the time scale 1/|α| of the run-time terms.
double errorDecayRate(const ObserverConfig& config);

}  // namespace reset_uio
