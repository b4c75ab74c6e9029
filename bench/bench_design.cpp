// Offline design speed for the paper example (the design-speed targets on the 2-core machine):
//   BM_LmiGrid/jobs        the 1000-point default grid of Theorem 1 on CSDP   (≤ 2 s)
//   BM_MonteCarlo/jobs     1000 trials of law 1 on the paper's printed design (≤ 1 s)
//   BM_SingleSdp           one grid point (the SDP + re-check + LMI-stab3 + sector)
//   BM_LmiGridRandom/n     the same grid for a random plant, n = 6, 10 (counter: feasible)
//   BM_MonteCarloRandom/n  1000 trials of law 1 on that plant's best grid point (largest t)
// Random plants: A = randn/√n, B, D one column each, p = n/2 outputs, C randn; the C-UIO by
// LQR with a random Y (E of full column rank, as Theorem 1's R = QE needs); a seed whose
// plant fails (UIO-Cond), detectability or the LMIs' preconditions is skipped. Monte
// Carlo: x(0) box [-20, 20]ⁿ, 3 uncertain states (8 vertices), as the paper's 1.
// jobs = 1 serial, 2 = worker processes (grid, CSDP is not thread-safe) or threads (Monte Carlo).
// Run: ./bench_design --benchmark_min_time=1 (one iteration of a grid is ~1 s; do not loop it).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <string>

#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/design/lmi_design.h"
#include "reset_uio/core/evaluation/monte_carlo.h"
#include "reset_uio/core/design/uio_design.h"

namespace {

std::string repoPath(const std::string& relative) {
  const std::string here = __FILE__;
  return here.substr(0, here.rfind('/')) + "/../" + relative;
}

const reset_uio::ObserverConfig& paperObserver() {
  static const reset_uio::ObserverConfig c =
      reset_uio::loadObserverConfig(repoPath("config/paper_example_observer.yaml"));
  return c;
}

reset_uio::Theorem1Data paperData() {
  const auto& c = paperObserver();
  return {c.cuio.N, c.cuio.M, c.cuio.E, c.plant.C};
}

void BM_LmiGrid(benchmark::State& state) {
  const reset_uio::Theorem1Data data = paperData();
  reset_uio::LmiOptions options;
  options.jobs = static_cast<int>(state.range(0));
  int feasible = 0;
  for (auto _ : state) {
    const auto solutions = reset_uio::solveGrid(data, reset_uio::defaultLmiGrid(), options);
    feasible = 0;
    for (const auto& s : solutions) feasible += s.feasible;
    benchmark::DoNotOptimize(feasible);
  }
  state.counters["feasible"] = feasible;
  state.counters["points"] = 1000;
}
BENCHMARK(BM_LmiGrid)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_MonteCarlo(benchmark::State& state) {
  reset_uio::MonteCarloOptions options;  // 1000 trials, seed 1, law 1
  options.jobs = static_cast<int>(state.range(0));
  double avg = 0.0;
  for (auto _ : state) {
    avg = reset_uio::runMonteCarlo(paperObserver(), options).avg_l2_improvement;
    benchmark::DoNotOptimize(avg);
  }
  state.counters["avg_l2_improvement"] = avg;
}
BENCHMARK(BM_MonteCarlo)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_SingleSdp(benchmark::State& state) {
  const reset_uio::Theorem1Data data = paperData();
  for (auto _ : state) {
    auto s = reset_uio::solveTheorem1(data, {1.1, 0.8, 1.0});
    benchmark::DoNotOptimize(s.t);
  }
}
BENCHMARK(BM_SingleSdp)->Unit(benchmark::kMicrosecond);

// A random plant of order n with a C-UIO that (UIO-Cond) admits, and its Theorem 1 data.
struct RandomDesign {
  reset_uio::ObserverConfig config;  // plant + C-UIO (reset part filled by bestReset)
  reset_uio::Theorem1Data data;
};

RandomDesign randomDesign(int n) {
  for (unsigned seed = 1;; ++seed) {
    std::mt19937 rng(1000u * static_cast<unsigned>(n) + seed);
    std::normal_distribution<double> g;
    const auto rnd = [&](int r, int c) { return reset_uio::Matrix(reset_uio::Matrix::NullaryExpr(r, c, [&] { return g(rng); })); };
    reset_uio::LinearSystem sys{rnd(n, n) / std::sqrt(double(n)), rnd(n, 1), rnd(n / 2, n), rnd(n, 1)};
    try {
      RandomDesign d;
      d.config.plant = sys;
      d.config.cuio = reset_uio::designCuio(sys, rnd(n, n / 2), {});  // random Y: E full column rank
      d.data = {d.config.cuio.N, d.config.cuio.M, d.config.cuio.E, sys.C};
      reset_uio::solveTheorem1(d.data, {1.0, 1.0, 1.0});  // throws if the LMIs cannot be posed
      return d;
    } catch (const reset_uio::Error&) {
      // not a UIO plant (rank, detectability): next seed
    }
  }
}

const RandomDesign& randomPlant(int n) {
  static std::map<int, RandomDesign> cache;
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, randomDesign(n)).first;
  return it->second;
}

void BM_LmiGridRandom(benchmark::State& state) {
  const RandomDesign& d = randomPlant(static_cast<int>(state.range(0)));
  reset_uio::LmiOptions options;
  int feasible = 0, solved = 0;
  double wall_ms = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const auto solutions = reset_uio::solveGrid(d.data, reset_uio::defaultLmiGrid(), options);
    wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    feasible = solved = 0;
    for (const auto& s : solutions) feasible += s.feasible, solved += !s.implied;
  }
  state.counters["feasible"] = feasible;
  state.counters["sdps_solved"] = solved;   // the rest implied infeasible by the λ_f skip
  state.counters["ms_per_sdp"] = solved ? wall_ms / solved : 0.0;
}
BENCHMARK(BM_LmiGridRandom)->Arg(6)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

void BM_MonteCarloRandom(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  reset_uio::ObserverConfig config = randomPlant(n).config;
  const auto solutions = reset_uio::solveGrid(randomPlant(n).data, reset_uio::defaultLmiGrid(), {});
  const reset_uio::LmiSolution* best = nullptr;
  for (const auto& s : solutions)
    if (s.feasible && (!best || s.t > best->t)) best = &s;
  if (!best) return state.SkipWithError("no feasible grid point for this random plant");
  config.reset = {best->P, best->F, best->A_R, best->point.lambda_f, best->point.lambda_j, best->point.tau_j, best->t};
  config.H = best->H;
  reset_uio::MonteCarloOptions options;  // 1000 trials, seed 1, law 1
  options.uncertain = {0, 1, 2};
  options.uncertain_given = true;
  double avg = 0.0;
  for (auto _ : state) {
    avg = reset_uio::runMonteCarlo(config, options).avg_l2_improvement;
    benchmark::DoNotOptimize(avg);
  }
  state.counters["avg_l2_improvement"] = avg;
}
BENCHMARK(BM_MonteCarloRandom)->Arg(6)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
