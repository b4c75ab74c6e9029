// ruio_design check OBSERVER.yaml [--json]: re-verifies an observer file against the C-UIO
// of (UIO-Cond) and Theorem 1, by eigenvalues in double precision (checkObserverDesign of
// design_check.h, the very checks reset_uio_node runs at start-up).
#include <cmath>
#include <iostream>

#include "cli_args.h"
#include "command.h"
#include "fault_table.h"
#include "output_format.h"
#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/design/design_check.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/design/uio_design.h"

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
    "Then what the C-UIO's residual y - C x_hat can see (fault_sensitivity.h): per fault direction\n"
    "u_j, y_j the DC gain of a constant fault and persistent / transient only / not detectable\n"
    "(--json \"fault_directions\").\n"
    "Exit codes: 0 all checks hold, 1 a check fails (the table says which and why),\n"
    "3 the file is malformed (the message names the field), 4 the file cannot be read.\n";

int run(const std::vector<std::string>& args) {
  const CliArgs cli(args, {}, {"json"});
  const ObserverConfig config = loadObserverConfig(cli.positional(0, "OBSERVER.yaml"));
  const std::vector<DesignCheck> checks = checkObserverDesign(config);
  std::vector<std::string> warnings;
  const double cond = conditionCD(config.plant);
  if (cond > kCdWarnCondition)
    warnings.push_back("C*D is ill-conditioned: condition number " + std::to_string(cond) +
                       " > 1e8 (E and M are accurate to about " +
                       std::to_string(static_cast<int>(16 - std::log10(cond))) + " digits)");
  for (const std::string& w : warnings) std::cerr << "ruio_design check: warning: " << w << "\n";
  bool all = true;
  for (const DesignCheck& c : checks) all = all && c.ok;
  std::string fault_error;  // the table needs N invertible: a failing design may have none
  nlohmann::json faults;
  std::string fault_text;
  try {
    faults = faultTableJson(config);
    fault_text = faultTableText(config);
  } catch (const Error& e) {
    fault_error = e.what();
  }
  if (cli.has("json")) {
    nlohmann::json out;
    out["ok"] = all;
    out["warnings"] = warnings;
    out["checks"] = nlohmann::json::array();
    for (const DesignCheck& c : checks)
      out["checks"].push_back({{"name", c.name}, {"ok", c.ok}, {"value", numberOrNull(c.value)},
                               {"detail", c.detail}});
    out["fault_directions"] = fault_error.empty() ? faults : nlohmann::json(nullptr);
    std::cout << out.dump(2) << "\n";
  } else {
    for (const DesignCheck& c : checks) {
      char line[64];
      std::snprintf(line, sizeof(line), "%-22s %-4s %13.6g  ", c.name.c_str(), c.ok ? "ok" : "FAIL", c.value);
      std::cout << line << c.detail << "\n";
    }
    std::cout << (all ? "all checks hold\n" : "some checks FAIL\n");
    std::cout << "\n" << (fault_error.empty() ? fault_text : "fault table not computed: " + fault_error + "\n");
  }
  if (!all)
    for (const DesignCheck& c : checks)
      if (!c.ok) std::cerr << "ruio_design check: " << c.name << " fails: " << c.detail << "\n";
  return all ? kOk : kCheckFailed;
}

const RegisterCommand kRegister({"check", "re-verify an observer file (Theorem 1, H, F sector)", kUsage, run});

}  // namespace
}  // namespace reset_uio::tools
