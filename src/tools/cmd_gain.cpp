// ruio_design gain PLANT.yaml [--method=lqr|optimal] [--json]: the LQR C-UIO gain against the
// Ceres-optimised one, J(K) = trace(X W₀) + w trace Σ (gain_optimizer.h).
#include <Eigen/Eigenvalues>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>

#include "cli_args.h"
#include "command.h"
#include "output_format.h"
#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/design/gain_optimizer.h"
#include "reset_uio/core/design/uio_design.h"
#include "reset_uio/core/io/yaml_fields.h"

namespace reset_uio::tools {
namespace {

const char* kUsage =
    "usage: ruio_design gain PLANT.yaml [--method=lqr|optimal] [--json]\n"
    "         [--weight=W] [--noise-sigma=S] [--initial-set=uniform|vertices]\n"
    "         [--box-lower=L1,..,Ln] [--box-upper=U1,..,Un] [--x-hat0=X1,..,Xn]\n"
    "         [--sweep=W1,W2,..] [--free-all] [--max-iterations=N]\n\n"
    "Compares the C-UIO gain K of LQR on the dual (identity weights unless uio/gain has Q, R)\n"
    "with the gain minimising the expected error energy over the known initial set:\n"
    "  J0(K) = E int_0^inf e'e dt = trace(X W0),   N'X + XN + I = 0,  N = MA - KC,\n"
    "  trace Sigma(K):  N Sigma + Sigma N' + sigma^2 L L' = 0,  L = K(I + CE) - MAE,\n"
    "  J(K) = J0(K) + w trace Sigma(K),  minimised by Ceres LBFGS from the LQR gain.\n"
    "W0 = E[e(0)e(0)'], e(0) = x_hat(0) - x(0), x(0) uniform on the box (or its corners).\n"
    "Prints K, eig(N), J0, trace Sigma, J for both gains and the improvement.\n"
    "Values come from uio/gain {weight, noise_sigma, initial_state_box {lower, upper}, x_hat0,\n"
    "initial_set} of PLANT.yaml; the flags override them.\n"
    "  --method=lqr       only the LQR gain (no optimisation)\n"
    "  --sweep=W1,..      also optimise for each weight w (shows that w > 0 keeps K bounded)\n"
    "  --free-all         optimise all n*p gain entries, also those that leave L unchanged\n"
    "                     (K -> K + a b', b'(I + CE) = 0): the noise term cannot bound them\n"
    "Exit codes: 0 ok, 2 bad arguments, 3 bad model / start gain not stabilising, 4 I/O error.\n";

struct GainReport {
  Matrix K;
  GainObjectiveValue value;
};

nlohmann::json eigJson(const Matrix& N) {
  const Eigen::VectorXcd eig = Eigen::EigenSolver<Matrix>(N, false).eigenvalues();
  nlohmann::json out = nlohmann::json::array();
  for (long i = 0; i < eig.size(); ++i) out.push_back({eig(i).real(), eig(i).imag()});
  return out;
}

nlohmann::json gainJson(const GainReport& g) {
  return {{"K", toJson(g.K)},
          {"eig_N", eigJson(g.value.N)},
          {"spectral_abscissa_N", g.value.spectral_abscissa},
          {"K_frobenius_norm", g.K.norm()},
          {"J0", numberOrNull(g.value.J0)},
          {"trace_sigma", numberOrNull(g.value.trace_sigma)},
          {"J", numberOrNull(g.value.J)}};
}

void printGain(std::ostream& out, const std::string& title, const GainReport& g) {
  out << title << "\n";
  printMatrix(out, "K", g.K);
  const Eigen::VectorXcd eig = Eigen::EigenSolver<Matrix>(g.value.N, false).eigenvalues();
  out << "eig(N) =";
  for (long i = 0; i < eig.size(); ++i)
    out << " " << eig(i).real() << (eig(i).imag() >= 0 ? "+" : "") << eig(i).imag() << "i";
  out << "\nJ0 = " << g.value.J0 << "   trace(Sigma) = " << g.value.trace_sigma
      << "   J = J0 + w trace(Sigma) = " << g.value.J << "   |K|_F = " << g.K.norm() << "\n\n";
}

double percentDrop(double from, double to) { return 100.0 * (from - to) / from; }

// The box of x(0): flags, else uio/gain/initial_state_box of the YAML (parsePlantConfig reads
// it for any gain method).
void readInitialSet(const CliArgs& cli, const PlantConfig& plant, GainSpec* spec) {
  const long n = plant.sys.n();
  auto vectorFlag = [&](const std::string& flag, Vector* out) {
    if (const auto v = cli.getVector(flag)) {
      if (v->size() != n)
        throw UsageError("--" + flag + " needs " + std::to_string(n) + " entries (n), got " +
                         std::to_string(v->size()));
      *out = *v;
    }
  };
  vectorFlag("box-lower", &spec->initial_lower);
  vectorFlag("box-upper", &spec->initial_upper);
  vectorFlag("x-hat0", &spec->x_hat0);
  if (spec->x_hat0.size() == 0) spec->x_hat0 = Vector::Zero(n);
  if (spec->initial_lower.size() == 0 || spec->initial_upper.size() == 0)
    throw UsageError(
        "the initial set is unknown: give --box-lower and --box-upper or "
        "uio/gain/initial_state_box {lower, upper} in the plant file");
  if (cli.has("initial-set")) {
    const std::string set = cli.get("initial-set", "uniform");
    if (set != "uniform" && set != "vertices")
      throw UsageError("--initial-set must be uniform or vertices, got '" + set + "'");
    spec->initial_vertices = set == "vertices";
  }
}

int run(const std::vector<std::string>& args) {
  const CliArgs cli(args,
                    {"method", "weight", "noise-sigma", "initial-set", "box-lower", "box-upper",
                     "x-hat0", "sweep", "max-iterations"},
                    {"json", "free-all"});
  const PlantConfig plant = loadPlantConfig(cli.positional(0, "PLANT.yaml"));
  const std::string method = cli.get("method", "optimal");
  if (method != "lqr" && method != "optimal")
    throw UsageError("--method must be lqr or optimal, got '" + method + "'");
  GainSpec spec = plant.gain;
  spec.weight = cli.getDouble("weight", spec.weight);
  spec.noise_sigma = cli.getDouble("noise-sigma", spec.noise_sigma);
  if (spec.weight < 0.0) throw UsageError("--weight must be >= 0");
  if (spec.noise_sigma < 0.0) throw UsageError("--noise-sigma must be >= 0");
  readInitialSet(cli, plant, &spec);
  GainOptimizerOptions options;
  options.hold_noise_free_gain = !cli.has("free-all");
  options.max_iterations = static_cast<int>(cli.getInt("max-iterations", options.max_iterations));
  if (options.max_iterations < 1) throw UsageError("--max-iterations must be >= 1");

  // LQR start gain: the design with the YAML's Q, R (identity by default).
  const CuioDesign lqr = lqrCuio(plant.sys, plant.Y, spec);
  const Matrix W0 =
      initialErrorMoment(spec.x_hat0, spec.initial_lower, spec.initial_upper, spec.initial_vertices);
  const GainObjective objective(plant.sys, lqr.E, W0, spec.noise_sigma, spec.weight);
  GainReport lqr_report{lqr.K, {}};
  objective.evaluate(lqr.K, &lqr_report.value, false);

  nlohmann::json out;
  out["n"] = plant.sys.n();
  out["p"] = plant.sys.p();
  out["m"] = plant.sys.m();
  out["W0"] = toJson(W0);
  out["initial_set"] = spec.initial_vertices ? "vertices" : "uniform";
  out["noise_sigma"] = spec.noise_sigma;
  out["weight"] = spec.weight;
  out["lqr"] = gainJson(lqr_report);
  const bool text = !cli.has("json");
  if (text) {
    std::cout << "C-UIO gain, n = " << plant.sys.n() << ", p = " << plant.sys.p()
              << ", m = " << plant.sys.m() << "; W0 = E[e(0)e(0)'] over the "
              << (spec.initial_vertices ? "box corners" : "uniform box")
              << "; noise sigma = " << spec.noise_sigma << ", weight w = " << spec.weight << "\n";
    printMatrix(std::cout, "W0", W0);
    std::cout << "\n";
    printGain(std::cout, "LQR gain (CARE on the dual):", lqr_report);
  }
  if (method == "lqr") {
    if (!text) std::cout << out.dump(2) << "\n";
    return kOk;
  }

  const GainOptimization opt = optimalGainFromLqr(plant.sys, lqr, W0, spec.noise_sigma, spec.weight, options);
  const GainReport opt_report{opt.K, opt.optimum};
  const double bound = spec.weight > 0.0 ? lqr_report.value.trace_sigma +
                                               (lqr_report.value.J0 - opt.optimum.J0) / spec.weight
                                         : std::numeric_limits<double>::infinity();
  out["optimal"] = gainJson(opt_report);
  out["optimal"]["iterations"] = opt.iterations;
  out["optimal"]["evaluations"] = opt.evaluations;
  out["optimal"]["rejected_evaluations"] = opt.rejected_evaluations;
  out["optimal"]["converged"] = opt.converged;
  out["optimal"]["bounded"] = opt.bounded;
  out["optimal"]["optimized_gain_entries"] = opt.optimized_dimensions;
  out["optimal"]["held_gain_entries"] = opt.held_dimensions;
  out["optimal"]["ceres_report"] = opt.report;
  out["improvement_J0_percent"] = percentDrop(lqr_report.value.J0, opt.optimum.J0);
  out["improvement_J_percent"] = percentDrop(lqr_report.value.J, opt.optimum.J);
  out["trace_sigma_bound"] = numberOrNull(bound);
  if (text) {
    printGain(std::cout, "optimal gain (Ceres LBFGS from the LQR gain, " +
                             std::to_string(opt.optimized_dimensions) + " of " +
                             std::to_string(opt.optimized_dimensions + opt.held_dimensions) +
                             " entries free):", opt_report);
    std::cout << opt.report << "\nHurwitz guard: " << opt.rejected_evaluations << " of "
              << opt.evaluations << " trial gains rejected\n";
    std::cout << std::setprecision(4) << "improvement: J0 " << lqr_report.value.J0 << " -> "
              << opt.optimum.J0 << " (" << percentDrop(lqr_report.value.J0, opt.optimum.J0)
              << " %), J " << lqr_report.value.J << " -> " << opt.optimum.J << " ("
              << percentDrop(lqr_report.value.J, opt.optimum.J) << " %)\n"
              << "trace(Sigma) " << lqr_report.value.trace_sigma << " -> "
              << opt.optimum.trace_sigma << ", bound trace Sigma(LQR) + (J0(LQR) - J0(opt))/w = "
              << bound << "\n";
    if (!opt.bounded)
      std::cout << "warning: nothing bounds the gain (w sigma^2 = 0"
                << (options.hold_noise_free_gain ? "" : " or --free-all")
                << "): the optimum runs off to large gains; set noise_sigma > 0 and weight > 0\n";
  }

  if (cli.has("sweep")) {
    const Vector weights = parseVector(cli.get("sweep", ""), "--sweep");
    out["sweep"] = nlohmann::json::array();
    if (text)
      std::cout << "\nweight sweep (noise sigma = " << spec.noise_sigma << "):\n"
                << "       w         J0   trace(Sigma)          J      |K|_F   max|eig(N)|  iter  conv\n";
    for (long i = 0; i < weights.size(); ++i) {
      if (weights(i) < 0.0) throw UsageError("--sweep weights must be >= 0");
      const GainOptimization r = optimalGainFromLqr(plant.sys, lqr, W0, spec.noise_sigma, weights(i), options);
      const double fastest = Eigen::EigenSolver<Matrix>(r.optimum.N, false).eigenvalues().cwiseAbs().maxCoeff();
      out["sweep"].push_back({{"weight", weights(i)}, {"J0", r.optimum.J0},
                              {"trace_sigma", r.optimum.trace_sigma}, {"J", r.optimum.J},
                              {"K_frobenius_norm", r.K.norm()}, {"max_abs_eig_N", fastest},
                              {"iterations", r.iterations}, {"converged", r.converged},
                              {"bounded", r.bounded}});
      if (text)
        std::cout << std::setw(8) << weights(i) << std::setw(11) << r.optimum.J0 << std::setw(15)
                  << r.optimum.trace_sigma << std::setw(11) << r.optimum.J << std::setw(11)
                  << r.K.norm() << std::setw(14) << fastest << std::setw(6) << r.iterations
                  << std::setw(6) << (r.converged ? "yes" : "no") << "\n";
    }
  }
  if (!text) std::cout << out.dump(2) << "\n";
  return kOk;
}

const RegisterCommand kRegister({"gain", "C-UIO gain: LQR vs Ceres-optimised J(K) over the initial set",
                                 kUsage, run});

}  // namespace
}  // namespace reset_uio::tools
