// Per-sample cost of the R-UIO step, as the node runs it for every accepted sample:
//   ResetObserver::flow(dt, u, y0, y1);  VertexSupervisor::flow(dt);  VertexSupervisor::decide();
// beside a "floor": a bare Eigen loop doing the same arithmetic into preallocated buffers
// (Z ← Φ Z + Γ₀ w₀ + Γ₁ (w₁ - w₀), E_v ← Φ E_v, s_i = e_viᵀ F e_vi, V_i = e_viᵀ P e_vi).
//
// n = 3 is the paper's design (config/paper_example_observer.yaml); n = 10, 20, 50 are
// random: N = S - 0.1 I - 0.1 QQᵀ/‖QQᵀ‖ (S skew, so Re λ(N) ∈ [-0.2, -0.1]), P = RRᵀ + I,
// F symmetric indefinite, H and A_R random; p = 2 outputs, q = 1 input as in the paper.
// Vertex counts 2, 16, 256, 1024 (random vertex errors; the box only fixes their count).
//
// Heap allocations are counted by interposing malloc/calloc/realloc (Eigen allocates with
// std::malloc, not operator new) and a global operator new; counting is switched on only
// inside the timed loop. Counters: allocs_per_step, bytes_per_step, law_holds (fraction of
// steps whose law condition held, i.e. whether decide() also evaluated the V_i).
//
// The supervisor is re-initialised to the same vertex errors every kReinitEvery steps
// (timing and counting paused) so the vertex errors never decay into denormals.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <random>
#include <string>

#include <yaml-cpp/yaml.h>

#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/io/diagnosis_options_io.h"
#include "reset_uio/core/io/estimator_options_io.h"
#include "reset_uio/core/diagnosis/diagnosis_outputs.h"
#include "reset_uio/core/observer/reset_observer.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/observer/vertex_supervisor.h"
#include "ros/paper_stream.h"

// ---------------------------------------------------------------- allocation counting
extern "C" void* __libc_malloc(size_t);
extern "C" void* __libc_calloc(size_t, size_t);
extern "C" void* __libc_realloc(void*, size_t);
extern "C" void __libc_free(void*);

namespace {
bool g_counting = false;
size_t g_allocs = 0, g_bytes = 0;
inline void count(size_t bytes) {
  if (g_counting) {
    ++g_allocs;
    g_bytes += bytes;
  }
}
}  // namespace

extern "C" void* malloc(size_t size) {
  count(size);
  return __libc_malloc(size);
}
extern "C" void* calloc(size_t n, size_t size) {
  count(n * size);
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, size_t size) {
  count(size);
  return __libc_realloc(p, size);
}
extern "C" void free(void* p) { __libc_free(p); }

void* operator new(size_t size) {
  count(size);
  if (void* p = __libc_malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, size_t) noexcept { __libc_free(p); }

// ---------------------------------------------------------------- problem set-up
namespace {
using reset_uio::Matrix;
using reset_uio::Vector;

constexpr double kDt = 0.01;
constexpr long kReinitEvery = 1024;

struct Problem {
  reset_uio::CuioDesign cuio;
  Matrix C, A_R, P, F, H, Ev0;
  Vector u, y0, y1, x_hat0;
};

// The repo root: RUIO_SOURCE_DIR if the build defines it, else derived from this file's path.
std::string sourceDir() {
#ifdef RUIO_SOURCE_DIR
  return RUIO_SOURCE_DIR;
#else
  const std::string file = __FILE__;
  return file.substr(0, file.rfind("/bench/"));
#endif
}

Problem paperProblem(long vertices, std::mt19937& rng) {
  const auto cfg = reset_uio::loadObserverConfig(sourceDir() + "/config/paper_example_observer.yaml");
  Problem pr;
  pr.cuio = cfg.cuio;
  pr.C = cfg.plant.C;
  pr.A_R = cfg.reset.A_R;
  pr.P = cfg.reset.P;
  pr.F = cfg.reset.F;
  pr.H = cfg.H.size() ? cfg.H : reset_uio::jumpMatrixH(cfg.reset.A_R, cfg.cuio.M);
  std::normal_distribution<double> g;
  pr.Ev0 = Matrix::NullaryExpr(3, vertices, [&] { return g(rng); });
  return pr;
}

Problem randomProblem(long n, long vertices, std::mt19937& rng) {
  std::normal_distribution<double> g;
  const auto rnd = [&](long r, long c) { return Matrix(Matrix::NullaryExpr(r, c, [&] { return g(rng); })); };
  const long p = 2, q = 1;
  Problem pr;
  const Matrix S = rnd(n, n), Q = rnd(n, n);
  const Matrix QQ = Q * Q.transpose();
  pr.cuio.N = (S - S.transpose()) / std::sqrt(double(n)) - 0.1 * Matrix::Identity(n, n) -
              0.1 * QQ / QQ.norm();
  pr.cuio.E = rnd(n, p);
  pr.cuio.M = rnd(n, n) / std::sqrt(double(n));
  pr.cuio.G = rnd(n, q);
  pr.cuio.L = rnd(n, p);
  pr.cuio.K = rnd(n, p);
  pr.C = rnd(p, n);
  pr.A_R = rnd(n, n) / std::sqrt(double(n));
  const Matrix R = rnd(n, n);
  pr.P = R * R.transpose() + Matrix::Identity(n, n);
  const Matrix W = rnd(n, n);
  pr.F = 0.5 * (W + W.transpose());  // indefinite (random symmetric)
  pr.H = 0.5 * rnd(n, n) / std::sqrt(double(n));
  pr.Ev0 = rnd(n, vertices);
  return pr;
}

Problem makeProblem(long n, long vertices) {
  std::mt19937 rng(12345u + unsigned(n) * 7919u + unsigned(vertices));
  Problem pr = n == 3 ? paperProblem(vertices, rng) : randomProblem(n, vertices, rng);
  std::normal_distribution<double> g;
  const long p = pr.C.rows(), q = pr.cuio.G.cols();
  pr.u = Vector::NullaryExpr(q, [&] { return g(rng); });
  pr.y0 = Vector::NullaryExpr(p, [&] { return g(rng); });
  pr.y1 = Vector::NullaryExpr(p, [&] { return g(rng); });
  pr.x_hat0 = Vector::Zero(pr.C.cols());
  return pr;
}

void setCounters(benchmark::State& state, size_t allocs, size_t bytes, long holds) {
  const double it = double(state.iterations());
  state.counters["allocs_per_step"] = benchmark::Counter(double(allocs) / it);
  state.counters["bytes_per_step"] = benchmark::Counter(double(bytes) / it);
  state.counters["law_holds"] = benchmark::Counter(double(holds) / it);
  state.counters["vertices"] = benchmark::Counter(double(state.range(1)));
}

// ---------------------------------------------------------------- the core step
void BM_CoreStep(benchmark::State& state) {
  const long n = state.range(0), nv = state.range(1);
  const Problem pr = makeProblem(n, nv);
  reset_uio::ResetObserver obs(pr.cuio, pr.C, pr.A_R);
  reset_uio::VertexSupervisor sup(pr.cuio.N, pr.P, pr.F, pr.H);  // law 1 (max), ε = 0.005
  obs.initialize(pr.x_hat0, pr.y0);
  sup.initialize(pr.Ev0);
  // Warm-up outside the timed loop: the discretiser's cache and τ_k's V_i(τ) are filled once.
  for (int i = 0; i < 4; ++i) {
    obs.flow(kDt, pr.u, pr.y0, pr.y1);
    sup.flow(kDt);
    benchmark::DoNotOptimize(sup.decide());
  }
  sup.initialize(pr.Ev0);
  long k = 0, holds = 0;
  g_allocs = g_bytes = 0;
  g_counting = true;
  for (auto _ : state) {
    obs.flow(kDt, pr.u, pr.y0, pr.y1);
    sup.flow(kDt);
    const reset_uio::SupervisorDecision d = sup.decide();
    holds += d.law.holds();
    benchmark::DoNotOptimize(d);
    benchmark::DoNotOptimize(obs.Z().data());
    if (++k == kReinitEvery) {
      g_counting = false;
      state.PauseTiming();
      sup.initialize(pr.Ev0, sup.time());
      k = 0;
      state.ResumeTiming();
      g_counting = true;
    }
  }
  g_counting = false;
  setCounters(state, g_allocs, g_bytes, holds);
}

// ---------------------------------------------------------------- the floor
void BM_Floor(benchmark::State& state) {
  const long n = state.range(0), nv = state.range(1);
  const Problem pr = makeProblem(n, nv);
  Matrix B(n, pr.cuio.G.cols() + pr.cuio.L.cols());
  B << pr.cuio.G, pr.cuio.L;
  const reset_uio::DiscreteStep st = reset_uio::discretize(pr.cuio.N, B, kDt);
  const Matrix &Phi = st.Phi, &G0 = st.Gamma0, &G1 = st.Gamma1, &P = pr.P, &F = pr.F;
  const long q = pr.u.size(), p = pr.y0.size();
  Vector w0(q + p), w1(q + p), dw(q + p), Z = pr.cuio.E * pr.y0, Zn(n);
  Matrix Ev = pr.Ev0, Evn(n, nv), FE(n, nv), PE(n, nv);
  Vector s(nv), V(nv), Vtau(nv);
  FE.noalias() = P * Ev;
  Vtau = Ev.cwiseProduct(FE).colwise().sum().transpose();
  const double eps = 0.005;
  long k = 0, holds = 0;
  g_allocs = g_bytes = 0;
  g_counting = true;
  for (auto _ : state) {
    w0.head(q) = pr.u;
    w0.tail(p) = pr.y0;
    w1.head(q) = pr.u;
    w1.tail(p) = pr.y1;
    dw = w1 - w0;
    Zn.noalias() = Phi * Z;
    Zn.noalias() += G0 * w0;
    Zn.noalias() += G1 * dw;
    Z.swap(Zn);
    Evn.noalias() = Phi * Ev;
    Ev.swap(Evn);
    FE.noalias() = F * Ev;
    s.noalias() = Ev.cwiseProduct(FE).colwise().sum().transpose();
    const bool law = s.maxCoeff() < 0.0;
    bool reset = false;
    if (law) {  // as decide(): the V_i only when the law holds
      PE.noalias() = P * Ev;
      V.noalias() = Ev.cwiseProduct(PE).colwise().sum().transpose();
      reset = (V.array() <= (1.0 - eps) * Vtau.array()).all();
    }
    holds += law;
    benchmark::DoNotOptimize(reset);
    benchmark::DoNotOptimize(Z.data());
    if (++k == kReinitEvery) {
      g_counting = false;
      state.PauseTiming();
      Ev = pr.Ev0;
      k = 0;
      state.ResumeTiming();
      g_counting = true;
    }
  }
  g_counting = false;
  setCounters(state, g_allocs, g_bytes, holds);
}

// ---------------------------------------------------------------- where the core allocates
// Heap allocations of each call of the step, counted separately (the time is of all three).
void BM_CoreStepAllocBreakdown(benchmark::State& state) {
  const long n = state.range(0), nv = state.range(1);
  const Problem pr = makeProblem(n, nv);
  reset_uio::ResetObserver obs(pr.cuio, pr.C, pr.A_R);
  reset_uio::VertexSupervisor sup(pr.cuio.N, pr.P, pr.F, pr.H);
  obs.initialize(pr.x_hat0, pr.y0);
  sup.initialize(pr.Ev0);
  obs.flow(kDt, pr.u, pr.y0, pr.y1);
  sup.flow(kDt);
  sup.initialize(pr.Ev0);
  size_t a_obs = 0, a_sup = 0, a_dec = 0, a_dec_hold = 0;
  long holds = 0, k = 0;
  for (auto _ : state) {
    g_allocs = 0;
    g_counting = true;
    obs.flow(kDt, pr.u, pr.y0, pr.y1);
    a_obs += g_allocs, g_allocs = 0;
    sup.flow(kDt);
    a_sup += g_allocs, g_allocs = 0;
    const reset_uio::SupervisorDecision d = sup.decide();
    g_counting = false;
    (d.law.holds() ? a_dec_hold : a_dec) += g_allocs;
    holds += d.law.holds();
    benchmark::DoNotOptimize(d);
    if (++k == kReinitEvery) {
      state.PauseTiming();
      sup.initialize(pr.Ev0, sup.time());
      k = 0;
      state.ResumeTiming();
    }
  }
  const double it = double(state.iterations());
  state.counters["obs_flow_allocs"] = double(a_obs) / it;
  state.counters["sup_flow_allocs"] = double(a_sup) / it;
  state.counters["decide_allocs_law_false"] = holds < state.iterations() ? double(a_dec) / (it - holds) : 0.0;
  state.counters["decide_allocs_law_true"] = holds ? double(a_dec_hold) / double(holds) : 0.0;
  state.counters["law_holds"] = double(holds) / it;
}
BENCHMARK(BM_CoreStepAllocBreakdown)->Args({3, 2})->Args({50, 1024})->ArgNames({"n", "Nv"});

// ---------------------------------------------------------------- flowToEvent
// The supervisor step the node and the simulator run (resets located inside the step):
// flowToEvent(dt), decide(), jump() if due. Allocations of the calls without an event
// inside the step (flowed = dt) and of those with one are counted apart.
void BM_FlowToEvent(benchmark::State& state) {
  const long n = state.range(0), nv = state.range(1);
  const Problem pr = makeProblem(n, nv);
  reset_uio::VertexSupervisor sup(pr.cuio.N, pr.P, pr.F, pr.H);
  sup.initialize(pr.Ev0);
  for (int i = 0; i < 4; ++i) sup.flowToEvent(kDt);  // fills the discretiser's cache
  sup.initialize(pr.Ev0);
  size_t a_plain = 0, a_event = 0;
  long plain = 0, events = 0, k = 0;
  for (auto _ : state) {
    g_allocs = 0;
    g_counting = true;
    const bool event = sup.flowToEvent(kDt) < kDt;
    const reset_uio::SupervisorDecision d = sup.decide();
    if (d.reset) sup.jump();
    g_counting = false;
    (event ? a_event : a_plain) += g_allocs;
    (event ? events : plain) += 1;
    if (++k == kReinitEvery) {
      state.PauseTiming();
      sup.initialize(pr.Ev0, sup.time());
      k = 0;
      state.ResumeTiming();
    }
  }
  state.counters["allocs_no_event"] = plain ? double(a_plain) / double(plain) : 0.0;
  state.counters["allocs_event"] = events ? double(a_event) / double(events) : 0.0;
  state.counters["event_share"] = double(events) / double(state.iterations());
}
BENCHMARK(BM_FlowToEvent)->Args({3, 2})->Args({10, 16})->Args({50, 1024})->ArgNames({"n", "Nv"});

// ---------------------------------------------------------------- the node's whole sample
// SampledEstimator::process, the per-sample path of reset_uio_node and `ruio_design replay`
// (validation, C-UIO baseline, R-UIO flow, located resets, estimates), on the paper
// example's 1 kHz stream (bench/ros/paper_stream.h: the node benchmark's): 20 s of samples,
// replayed from t = 0 with a restart (gap) at the wrap. Counters: allocations and resets
// per sample (the Sample's own vectors are built outside the loop, as the node's message is).
// The paper example's observer, node params and 20 s of its 1 kHz stream
// (bench/ros/paper_stream.h: the node benchmark's).
struct PaperSamples {
  reset_uio::ObserverConfig cfg = reset_uio::loadObserverConfig(sourceDir() + "/config/paper_example_observer.yaml");
  YAML::Node node = YAML::LoadFile(sourceDir() + "/config/paper_example_node.yaml");
  reset_uio::EstimatorOptions opt = reset_uio::parseEstimatorOptions(node, 3, "~");
  std::vector<reset_uio::Sample> samples = stream(20000, 1e-3);

  static std::vector<reset_uio::Sample> stream(size_t count, double h) {
    reset_uio::bench::PaperStream plant(sourceDir() + "/config/paper_example_plant.yaml", h);
    std::vector<reset_uio::Sample> out(count);
    for (auto& s : out) {
      s.t = plant.t();
      s.u = plant.u();
      s.y = plant.y();
      plant.step(s.u);
    }
    return out;
  }
};

void BM_SampledEstimatorProcess(benchmark::State& state) {
  PaperSamples paper;
  const auto& cfg = paper.cfg;
  const auto& opt = paper.opt;
  auto& samples = paper.samples;
  reset_uio::SampledEstimator est(cfg, opt);
  size_t k = 0, allocs = 0;
  long resets = 0;
  double t_offset = 0.0;
  g_allocs = 0;
  for (auto _ : state) {
    reset_uio::Sample& s = samples[k];
    const double t_data = s.t;
    s.t = t_data + t_offset;
    g_counting = true;
    const reset_uio::EstimatorStep step = est.process(s);
    g_counting = false;
    s.t = t_data;
    resets += long(step.resets.size());
    benchmark::DoNotOptimize(est.estimate().data());
    if (++k == samples.size()) {  // next lap: a gap > max_gap restarts the observer
      k = 0;
      t_offset += samples.back().t + 2.0 * opt.max_gap;
    }
  }
  allocs = g_allocs;
  const double it = double(state.iterations());
  state.counters["allocs_per_sample"] = double(allocs) / it;
  state.counters["resets_per_sample"] = double(resets) / it;
}
BENCHMARK(BM_SampledEstimatorProcess);

// The same sample with everything else the node computes from the estimator per y (the interval, v̂, residual and alarm):
// the two certified intervals (interval_inflation.h) and the fault-diagnosis outputs
// (diagnosis_outputs.h: v̂, r and the detector). Against BM_SampledEstimatorProcess: their cost.
void BM_SampledEstimatorWithOutputs(benchmark::State& state) {
  PaperSamples paper;
  const auto& cfg = paper.cfg;
  const auto& opt = paper.opt;
  auto& samples = paper.samples;
  const YAML::Node& node = paper.node;
  reset_uio::SampledEstimator est(cfg, opt);
  reset_uio::DiagnosisOutputs diagnosis(cfg, reset_uio::parseDiagnosisOptions(node, "~"));
  size_t k = 0;
  double t_offset = 0.0;
  for (auto _ : state) {
    reset_uio::Sample& s = samples[k];
    const double t_data = s.t;
    s.t = t_data + t_offset;
    const reset_uio::EstimatorStep step = est.process(s);
    const reset_uio::StateInterval r = est.interval(), c = est.baselineInterval();
    diagnosis.follow(est, s, step);
    s.t = t_data;
    benchmark::DoNotOptimize(r.lower.data());
    benchmark::DoNotOptimize(c.upper.data());
    benchmark::DoNotOptimize(diagnosis.residual().data());
    if (++k == samples.size()) {
      k = 0;
      t_offset += samples.back().t + 2.0 * opt.max_gap;
    }
  }
}
BENCHMARK(BM_SampledEstimatorWithOutputs);

// ---------------------------------------------------------------- located resets
// The cost of locating reset instants (VertexSupervisor::flowToEvent's root finding), on
// the paper example with 8 vertices (box ±2, x̂(0) = 0), samples of y = u = 0 every
// range(1) ms: law range(0). With law 3 and 0.5 s samples the observer chatters: every
// sample locates up to 100 resets, the fuzzer's slowest input class. A gap restarts the
// observer every 10 s of samples so the errors never decay away. Counters: resets per sample and
// the time per located reset (all of the sample's time charged to its resets).
void BM_LocatedResets(benchmark::State& state) {
  const double dt = double(state.range(1)) * 1e-3;
  const auto cfg = reset_uio::loadObserverConfig(sourceDir() + "/config/paper_example_observer.yaml");
  reset_uio::EstimatorOptions opt;
  opt.supervisor.law = static_cast<reset_uio::ResetLaw>(state.range(0));
  opt.box_lower = Vector::Constant(3, -2.0);
  opt.box_upper = Vector::Constant(3, 2.0);
  opt.x_hat0 = Vector::Zero(3);
  opt.max_gap = 1.5 * dt;
  const long episode = std::lround(10.0 / dt);
  reset_uio::SampledEstimator est(cfg, opt);
  reset_uio::Sample s;
  s.u = Vector::Zero(cfg.plant.q());
  s.y = Vector::Zero(cfg.plant.p());
  long resets = 0, k = 0;
  for (auto _ : state) {
    s.t += (++k % episode == 0) ? 2.0 * dt : dt;  // a gap > max_gap: restart
    resets += long(est.process(s).resets.size());
  }
  const double it = double(state.iterations());
  state.counters["resets_per_sample"] = double(resets) / it;
  if (resets > 0)  // CPU seconds / (resets · 1e-6) = µs per reset
    state.counters["us_per_reset"] = benchmark::Counter(
        double(resets) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_LocatedResets)->Args({1, 500})->Args({3, 500})->Args({3, 1})->ArgNames({"law", "dt_ms"});

void Args(benchmark::internal::Benchmark* b) {
  for (long n : {3, 10, 20, 50})
    for (long nv : {2, 16, 256, 1024}) b->Args({n, nv});
  b->ArgNames({"n", "Nv"});
}

BENCHMARK(BM_CoreStep)->Apply(Args);
BENCHMARK(BM_Floor)->Apply(Args);

}  // namespace

BENCHMARK_MAIN();
