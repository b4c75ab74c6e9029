#include "reset_uio/core/design/design_check.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "reset_uio/core/design/discrete_uio_design.h"
#include "reset_uio/core/design/lmi_design.h"
#include "reset_uio/core/numerics/discretization.h"
#include "reset_uio/core/common/number_text.h"
#include "reset_uio/core/observer/reset_observer.h"
#include "reset_uio/core/design/uio_design.h"

namespace reset_uio {

namespace {

// Theorem 1's data in the observer's domain (the discrete periods as design certified them).
Theorem1Data theorem1DataOf(const ObserverConfig& c) {
  if (c.domain != DesignDomain::kDiscrete) return {c.cuio.N, c.cuio.M, c.cuio.E, c.plant.C};
  return discreteTheorem1Data(c.plant, c.cuio, c.period(), c.sample_jitter);
}

void flowChecksContinuous(const ObserverConfig& c, std::vector<DesignCheck>& checks) {
  const Matrix& N = c.cuio.N;
  const double abscissa = spectralAbscissa(N);
  checks.push_back({"N_hurwitz", abscissa < 0.0, abscissa, "max Re eig(N) must be < 0"});
  const Matrix N_expected = c.cuio.M * c.plant.A - c.cuio.K * c.plant.C;
  const double n_err = (N - N_expected).norm() / std::max(1.0, N.norm());
  checks.push_back({"N_equals_MA_minus_KC", n_err < 1e-6, n_err, "relative |N - (MA - KC)|_F"});
  const CuioResiduals res = cuioResiduals(c.plant, c.cuio);
  checks.push_back({"MD_zero", res.md <= kCuioIdentityTolerance, res.md,
                    "relative |MD|/(|M||D|) must be <= 1e-8 (UIO-Cond)"});
  checks.push_back({"error_identity", res.lc <= kCuioIdentityTolerance, res.lc,
                    "relative |LC - MA + NM| must be <= 1e-8 (e = Z - Mx obeys e' = Ne)"});
}

// (UIO-Cond_d) on the plant sampled at the design's period h₀ = 1/sample_rate.
void flowChecksDiscrete(const ObserverConfig& c, const LmiGridPoint&, std::vector<DesignCheck>& checks) {
  const Matrix& N = c.cuio.N;
  const double radius = spectralRadius(N);
  checks.push_back({"N_schur", radius < 1.0, radius, "max |eig(N)| must be < 1 (discrete design)"});
  const LinearSystem sys_d = zohDiscretize(c.plant, c.period());
  const Matrix N_expected = c.cuio.M * sys_d.A - c.cuio.K * c.plant.C;
  const double n_err = (N - N_expected).norm() / std::max(1.0, N.norm());
  checks.push_back({"N_equals_MPhi_minus_KC", n_err < 1e-6, n_err,
                    "relative |N - (M Phi - KC)|_F, Phi = exp(A / sample_rate)"});
  const CuioResiduals res = cuioResiduals(sys_d, c.cuio);
  checks.push_back({"MGamma_v_zero", res.md <= kCuioIdentityTolerance, res.md,
                    "relative |M Gamma_v|/(|M||Gamma_v|) must be <= 1e-8 (UIO-Cond_d)"});
  checks.push_back({"error_identity", res.lc <= kCuioIdentityTolerance, res.lc,
                    "relative |LC - M Phi + NM| must be <= 1e-8 (eps_{k+1} = N eps_k)"});
}

}  // namespace

std::vector<DesignCheck> checkObserverDesign(const ObserverConfig& c) {
  std::vector<DesignCheck> checks;
  const Matrix& M = c.cuio.M;
  const LmiGridPoint pt{c.reset.lambda_f, c.reset.lambda_j, c.reset.tau_j};
  const Matrix H = jumpMatrixH(c.reset.A_R, M);  // (error-dynamic)

  const bool discrete = c.domain == DesignDomain::kDiscrete;
  if (discrete) {
    flowChecksDiscrete(c, pt, checks);
  } else {
    flowChecksContinuous(c, checks);
  }
  const bool grid_ok = pt.lambda_f > 0.0 && pt.tau_j > 0.0 && pt.lambda_j > 0.0 && pt.lambda_j <= 1.0;
  checks.push_back({"grid_point", grid_ok, pt.lambda_f,
                    "reset/lambda_f > 0, 0 < reset/lambda_j <= 1, reset/tau_j > 0 (Theorem 1)"});
  const Theorem1Margins m = theorem1Margins(theorem1DataOf(c), c.reset.P, c.reset.F, H, pt);
  checks.push_back({"P_positive_definite", m.p > 0.0, m.p, "min eig(P) must be > 0"});
  checks.push_back({"P_conditioning", m.p_ratio >= kMinPConditionRatio, m.p_ratio,
                    "min eig(P)/max eig(P) must be >= 1e-8 (else P is numerically singular and "
                    "the margins certify nothing)"});
  checks.push_back({discrete ? "LMI-stab1_d" : "LMI-stab1", m.lmi1 > 0.0, m.lmi1,
                    discrete ? "min over the certified periods h_i of min eig(exp(-lambda_f h_i) P - h_i F - N_i'P N_i) must be > 0"
                             : "-max eig(N'P + PN + lambda_f P + F) must be > 0"});
  if (discrete && c.sample_jitter > 0.0) {
    const JitterCertificate j = jitterCover(c.plant, c.cuio, c.period(), c.sample_jitter, c.reset.P, c.reset.F, pt.lambda_f);
    checks.push_back({"jitter_gaps", j.covered, j.worst_gap,
                      "LMI-stab1_d for every period of sample_rate +- sample_jitter: the margin on " +
                          std::to_string(j.periods) + " periods minus the gap bound between them (remainder " +
                          formatShort(j.remainder_bound) + ") must be > 0"});
  }
  checks.push_back({"LMI-stab2", m.lmi2 >= 0.0, m.lmi2,
                    "min eig([[lambda_j P + tau_j F, (Q - QM + PM)'], [Q - QM + PM, P]]) must be >= 0"});
  const Vector evF = Eigen::SelfAdjointEigenSolver<Matrix>(c.reset.F).eigenvalues();
  checks.push_back({"F_indefinite", isIndefinite(c.reset.F), evF.minCoeff(),
                    "F needs eigenvalues of both signs to define a sector (min eig shown, max " +
                        std::to_string(evF.maxCoeff()) + ")"});
  const Stab3Result s3 = bestStab3(H, c.reset.F);
  checks.push_back({"LMI-stab3", s3.acceptable(), s3.lambda_min,
                    std::string(s3.verdict()) + ": max over tau_w of min eig(H'FH + tau_w F) at tau_w = " +
                        std::to_string(s3.tau_w) + " (tolerance " + std::to_string(s3.tolerance) + ")"});

  // e⁺ = H e through the observer's own jump (R-Obs), on random states.
  ResetObserver obs(c.cuio, c.plant.C, c.reset.A_R);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  double worst = 0.0;
  const long n = c.plant.n();
  for (int k = 0; k < 20; ++k) {
    Vector x(n), xh(n);
    for (long i = 0; i < n; ++i) {
      x(i) = u(rng);
      xh(i) = u(rng);
    }
    const Vector y = c.plant.C * x;
    obs.initialize(xh, y);
    const Vector e = obs.estimate(y) - x;
    obs.jump(y);
    const Vector e_plus = obs.estimate(y) - x;
    worst = std::max(worst, (e_plus - H * e).norm() / std::max(1.0, e.norm()));
  }
  checks.push_back({"jump_consistency", worst < 1e-9, worst,
                    "relative |e+ - H e| over 20 random (x, x_hat) with the observer's jump"});
  return checks;
}

std::string failedChecks(const std::vector<DesignCheck>& checks) {
  std::string out;
  for (const DesignCheck& c : checks)
    if (!c.ok)
      out += (out.empty() ? "" : "; ") + c.name + " = " + formatShort(c.value) + " (" + c.detail + ")";
  return out;
}

}  // namespace reset_uio
