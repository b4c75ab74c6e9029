// ruio_design check OBSERVER.yaml [--json]: re-verifies an observer file against the C-UIO
// of (UIO-Cond) and Theorem 1, by eigenvalues in double precision.
#include <cmath>
#include <iostream>
#include <random>

#include "cli_args.h"
#include "command.h"
#include "output_format.h"
#include "reset_uio/core/config_io.h"
#include "reset_uio/core/lmi_design.h"
#include "reset_uio/core/reset_observer.h"
#include "reset_uio/core/uio_design.h"

namespace reset_uio::tools {
namespace {

const char* kUsage =
    "usage: ruio_design check OBSERVER.yaml [--json]\n\n"
    "Re-verifies an observer file: N = MA - KC Hurwitz, (LMI-stab1) and (LMI-stab2) at the\n"
    "file's lambda_f, lambda_j, tau_j with Q = P A_R (eigenvalue margins), P > 0, F indefinite,\n"
    "(LMI-stab3) with the best tau_w (holds, or marginal: true up to rounding), and that the\n"
    "observer's jump (R-Obs) gives e+ = H e with H = A_R - A_R M + M; numerics: MD = 0 and\n"
    "LC - MA + NM = 0 to 1e-8 relative, min/max eig(P) >= 1e-8; cond(CD) > 1e8 is a warning\n"
    "(stderr, --json \"warnings\").\n"
    "Exit codes: 0 all checks hold, 1 a check fails (the table says which and why),\n"
    "3 the file is malformed (the message names the field), 4 the file cannot be read.\n";

struct Check {
  std::string name;
  bool ok = false;
  double value = 0.0;
  std::string detail;
};

std::vector<Check> runChecks(const ObserverConfig& c) {
  std::vector<Check> checks;
  const Matrix& N = c.cuio.N;
  const Matrix& M = c.cuio.M;
  const LmiGridPoint pt{c.reset.lambda_f, c.reset.lambda_j, c.reset.tau_j};
  const Matrix H = jumpMatrixH(c.reset.A_R, M);  // (error-dynamic)

  const double abscissa = spectralAbscissa(N);
  checks.push_back({"N_hurwitz", abscissa < 0.0, abscissa, "max Re eig(N) must be < 0"});
  const Matrix N_expected = M * c.plant.A - c.cuio.K * c.plant.C;
  const double n_err = (N - N_expected).norm() / std::max(1.0, N.norm());
  checks.push_back({"N_equals_MA_minus_KC", n_err < 1e-6, n_err, "relative |N - (MA - KC)|_F"});
  const CuioResiduals res = cuioResiduals(c.plant, c.cuio);
  checks.push_back({"MD_zero", res.md <= kCuioIdentityTolerance, res.md,
                    "relative |MD|/(|M||D|) must be <= 1e-8 (UIO-Cond)"});
  checks.push_back({"error_identity", res.lc <= kCuioIdentityTolerance, res.lc,
                    "relative |LC - MA + NM| must be <= 1e-8 (e = Z - Mx obeys e' = Ne)"});
  const bool grid_ok = pt.lambda_f > 0.0 && pt.tau_j > 0.0 && pt.lambda_j > 0.0 && pt.lambda_j <= 1.0;
  checks.push_back({"grid_point", grid_ok, pt.lambda_f,
                    "reset/lambda_f > 0, 0 < reset/lambda_j <= 1, reset/tau_j > 0 (Theorem 1)"});
  const Theorem1Margins m = theorem1Margins(N, c.reset.P, c.reset.F, H, pt);
  checks.push_back({"P_positive_definite", m.p > 0.0, m.p, "min eig(P) must be > 0"});
  checks.push_back({"P_conditioning", m.p_ratio >= kMinPConditionRatio, m.p_ratio,
                    "min eig(P)/max eig(P) must be >= 1e-8 (else P is numerically singular and "
                    "the margins certify nothing)"});
  checks.push_back({"LMI-stab1", m.lmi1 > 0.0, m.lmi1,
                    "-max eig(N'P + PN + lambda_f P + F) must be > 0"});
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

int run(const std::vector<std::string>& args) {
  const CliArgs cli(args, {}, {"json"});
  const ObserverConfig config = loadObserverConfig(cli.positional(0, "OBSERVER.yaml"));
  const std::vector<Check> checks = runChecks(config);
  std::vector<std::string> warnings;
  const double cond = conditionCD(config.plant);
  if (cond > kCdWarnCondition)
    warnings.push_back("C*D is ill-conditioned: condition number " + std::to_string(cond) +
                       " > 1e8 (E and M are accurate to about " +
                       std::to_string(static_cast<int>(16 - std::log10(cond))) + " digits)");
  for (const std::string& w : warnings) std::cerr << "ruio_design check: warning: " << w << "\n";
  bool all = true;
  for (const Check& c : checks) all = all && c.ok;
  if (cli.has("json")) {
    nlohmann::json out;
    out["ok"] = all;
    out["warnings"] = warnings;
    out["checks"] = nlohmann::json::array();
    for (const Check& c : checks)
      out["checks"].push_back({{"name", c.name}, {"ok", c.ok}, {"value", numberOrNull(c.value)},
                               {"detail", c.detail}});
    std::cout << out.dump(2) << "\n";
  } else {
    for (const Check& c : checks) {
      char line[64];
      std::snprintf(line, sizeof(line), "%-22s %-4s %13.6g  ", c.name.c_str(), c.ok ? "ok" : "FAIL", c.value);
      std::cout << line << c.detail << "\n";
    }
    std::cout << (all ? "all checks hold\n" : "some checks FAIL\n");
  }
  if (!all)
    for (const Check& c : checks)
      if (!c.ok) std::cerr << "ruio_design check: " << c.name << " fails: " << c.detail << "\n";
  return all ? kOk : kCheckFailed;
}

const RegisterCommand kRegister({"check", "re-verify an observer file (Theorem 1, H, F sector)", kUsage, run});

}  // namespace
}  // namespace reset_uio::tools
