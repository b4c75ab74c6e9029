// ruio_design cuio PLANT.yaml [--json]: the C-UIO of (UIO-Cond) and its checks.
#include <Eigen/Eigenvalues>
#include <iostream>

#include "cli_args.h"
#include "command.h"
#include "output_format.h"
#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/design/uio_design.h"

namespace reset_uio::tools {
namespace {

const char* kUsage =
    "usage: ruio_design cuio PLANT.yaml [--json]\n\n"
    "Designs the conventional UIO (UIO-Cond) of the plant x' = Ax + Bu + Dv, y = Cx:\n"
    "E = -D(CD)^+ + Y(I - CD(CD)^+), M = I + EC, K by LQR on the dual (CARE, SLICOT SB02MD)\n"
    "or given, N = MA - KC, G = MB, L = K(I + CE) - MAE. Prints the matrices, eig(N) and the\n"
    "checks (rank(CD) = rank(D), MD = 0, (C, MA) detectable, N Hurwitz).\n"
    "Exit codes: 0 ok, 2 bad arguments, 3 the model fails a check (the message says which),\n"
    "4 I/O error.\n";

int run(const std::vector<std::string>& args) {
  const CliArgs cli(args, {}, {"json"});
  const PlantConfig plant = loadPlantConfig(cli.positional(0, "PLANT.yaml"));
  const CuioDesign d = designCuio(plant.sys, plant.Y, plant.gain);
  const Eigen::VectorXcd eig = Eigen::EigenSolver<Matrix>(d.N, false).eigenvalues();
  const double md = (d.M * plant.sys.D).norm();
  const CuioResiduals residuals = cuioResiduals(plant.sys, d);
  for (const std::string& w : d.warnings) std::cerr << "ruio_design cuio: warning: " << w << "\n";
  if (cli.has("json")) {
    nlohmann::json out;
    out["E"] = toJson(d.E);
    out["M"] = toJson(d.M);
    out["G"] = toJson(d.G);
    out["N"] = toJson(d.N);
    out["L"] = toJson(d.L);
    out["K"] = toJson(d.K);
    out["eig_N"] = nlohmann::json::array();
    for (long i = 0; i < eig.size(); ++i) out["eig_N"].push_back({eig(i).real(), eig(i).imag()});
    out["checks"] = {{"rank_CD_equals_rank_D", true}, {"MD_norm", md},
                     {"detectable_C_MA", true}, {"N_hurwitz", true},
                     {"spectral_abscissa_N", spectralAbscissa(d.N)},
                     {"cond_CD", numberOrNull(conditionCD(plant.sys))},
                     {"MD_relative", residuals.md}, {"error_identity_relative", residuals.lc}};
    out["warnings"] = d.warnings;
    std::cout << out.dump(2) << "\n";
    return kOk;
  }
  for (const auto& [name, M] : {std::pair<const char*, const Matrix*>{"E", &d.E}, {"M", &d.M},
                                {"G", &d.G}, {"K", &d.K}, {"N", &d.N}, {"L", &d.L}})
    printMatrix(std::cout, name, *M);
  std::cout << "eig(N) =";
  for (long i = 0; i < eig.size(); ++i)
    std::cout << " " << eig(i).real() << (eig(i).imag() >= 0 ? "+" : "") << eig(i).imag() << "i";
  std::cout << "\nchecks: D full column rank ok, rank(CD) = rank(D) ok, |MD| = " << md
            << ", (C, MA) detectable ok, N Hurwitz ok (max Re = " << spectralAbscissa(d.N) << ")\n"
            << "numerics: cond(CD) = " << conditionCD(plant.sys) << ", |MD|/(|M||D|) = " << residuals.md
            << ", |LC - MA + NM| relative = " << residuals.lc << ", " << d.warnings.size()
            << " warning(s)\n";
  return kOk;
}

const RegisterCommand kRegister({"cuio", "C-UIO design (E, M, G, N, L, K) and checks", kUsage, run});

}  // namespace
}  // namespace reset_uio::tools
