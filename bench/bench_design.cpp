// Offline design speed for the paper example (issue #3 targets on the 2-core machine):
//   BM_LmiGrid/jobs        the 1000-point default grid of Theorem 1 on CSDP   (≤ 2 s)
//   BM_MonteCarlo/jobs     1000 trials of law 1 on the paper's printed design (≤ 1 s)
//   BM_SingleSdp           one grid point (the SDP + re-check + LMI-stab3 + sector)
// jobs = 1 serial, 2 = worker processes (grid, CSDP is not thread-safe) or threads (Monte Carlo).
// Run: ./bench_design --benchmark_min_time=1 (one iteration of a grid is ~1 s; do not loop it).
#include <benchmark/benchmark.h>

#include <string>

#include "reset_uio/core/config_io.h"
#include "reset_uio/core/lmi_design.h"
#include "reset_uio/core/monte_carlo.h"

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

}  // namespace

BENCHMARK_MAIN();
