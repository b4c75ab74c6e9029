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

struct ObserverConfig {
  LinearSystem plant;
  CuioDesign cuio;
  ResetDesign reset;
  Matrix H;                                  // = jumpMatrixH(A_R, M)
  std::map<std::string, std::string> notes;  // design report summary, free text
  // The sensor the design was made for (top-level keys `sample_rate`, Hz, and `noise_sigma`,
  // std in units of y; 0 = not declared). Loaded into the node's namespace with the file,
  // `noise_sigma` is the node's default noise_sigma (its auto reset floor).
  double sample_rate = 0.0, noise_sigma = 0.0;

  // Sizes agree with the plant, all finite, P = Pᵀ > 0, F = Fᵀ, N Hurwitz.
  // Throws Error naming the matrix.
  void validate() const;
};

}  // namespace reset_uio
