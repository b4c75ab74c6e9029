#include "reset_uio/core/simulation/simulator.h"

#include <cmath>
#include <limits>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/common/number_text.h"
#include "reset_uio/core/observer/hull_interval.h"
#include "reset_uio/core/model/initial_box.h"
#include "reset_uio/core/observer/reset_observer.h"

namespace reset_uio {

void SimulationOptions::validate(int n) const {
  if (x0.size() != n) throw Error(ErrorKind::kSize, "x0", "needs " + std::to_string(n) + " entries");
  requireFinite(x0, "x0");
  if (x_hat0.size() != 0 && x_hat0.size() != n)
    throw Error(ErrorKind::kSize, "x_hat0", "needs " + std::to_string(n) + " entries");
  InitialBox{box_lower, box_upper}.validate(n, "initial_state_box");
  validateSlabK(slab_k);
  if (!(t_end > 0.0) || !std::isfinite(t_end)) throw Error(ErrorKind::kConfig, "t_end", "must be > 0");
  if (!(dt > 0.0) || !std::isfinite(dt) || dt > t_end)
    throw Error(ErrorKind::kConfig, "dt", "must be > 0 and at most t_end");
  if (t_end / dt > 1e8) throw Error(ErrorKind::kConfig, "dt", "more than 1e8 steps");
  supervisor.validate();
}

double SimulationResult::firstResetTime() const {
  return resets.empty() ? std::numeric_limits<double>::quiet_NaN() : resets.front().t;
}

namespace {

// [x; Z_reset; Z_baseline]' = [[A, 0, 0], [LC, N, 0], [LC, 0, N]] [...] + [[B, D], [G, 0], [G, 0]] [u; v]
CachedDiscretizer jointFlow(const ObserverConfig& c) {
  const long n = c.plant.n(), q = c.plant.q(), m = c.plant.m();
  Matrix A = Matrix::Zero(3 * n, 3 * n), B = Matrix::Zero(3 * n, q + m);
  A.topLeftCorner(n, n) = c.plant.A;
  for (long k = 1; k <= 2; ++k) {
    A.block(k * n, 0, n, n) = c.cuio.L * c.plant.C;
    A.block(k * n, k * n, n, n) = c.cuio.N;
    B.block(k * n, 0, n, q) = c.cuio.G;
  }
  B.block(0, 0, n, q) = c.plant.B;
  B.block(0, q, n, m) = c.plant.D;
  return CachedDiscretizer(A, B);
}

}  // namespace

Vector signalAt(const SignalFn& fn, double t, long size, const char* name) {
  if (!fn) return Vector::Zero(size);
  Vector v = fn(t);
  if (v.size() != size) throw Error(ErrorKind::kSize, name, "signal has the wrong size");
  return v;
}

SimulationResult simulate(const ObserverConfig& config, const SimulationOptions& options) {
  const long n = config.plant.n(), q = config.plant.q(), m = config.plant.m();
  if (config.domain == DesignDomain::kDiscrete)  // its map exists at the sample instants only
    throw Error(ErrorKind::kConfig, "domain",
                "a discrete design (" + formatShort(config.sample_rate) +
                    " Hz) runs on samples: simulate it with --sample-rate (simulateSampled), not the exact path");
  options.validate(static_cast<int>(n));
  const Matrix& C = config.plant.C;
  // x̂(0) given (empty = 0), or from y(0) = C x(0) without noise (σ = 0: the face through y(0))
  const InitialVertexSet start = initialVertexSet(
      options.x_hat0_mode, options.x_hat0.size() ? options.x_hat0 : Vector::Zero(n),
      InitialBox{options.box_lower, options.box_upper}, C, C * options.x0, options.slab_k, 0.0);

  ResetObserver observer(config.cuio, C, config.reset.A_R);
  ResetObserver baseline(config.cuio, C);
  observer.initialize(start.x_hat0, C * options.x0);
  baseline.initialize(start.x_hat0, C * options.x0);
  VertexSupervisor supervisor(config.cuio.N, config.reset.P, config.reset.F, config.H, options.supervisor);
  supervisor.initialize(start.vertexErrors());
  // The C-UIO's vertices: the same e_vi(0), flowed without jumps (its certified interval).
  SupervisorOptions no_reset = options.supervisor;
  no_reset.enable_reset = false;
  VertexSupervisor baseline_vertices(config.cuio.N, config.reset.P, config.reset.F, config.H, no_reset);
  baseline_vertices.initialize(start.vertexErrors());
  ErrorMetrics reset_metrics(config.cuio.N, options.settling), base_metrics(config.cuio.N, options.settling);
  CachedDiscretizer joint = jointFlow(config);

  SimulationResult result;
  result.x_hat0 = start.x_hat0;
  result.start_note = start.note;
  Vector xi(3 * n), w(q + m);
  xi << options.x0, observer.Z(), baseline.Z();
  const auto record = [&](double t) {
    if (!options.record) return;
    Trajectory& tr = result.trajectory;
    const Vector x = xi.head(n), y = C * x;
    tr.t.push_back(t);
    tr.x.push_back(x);
    tr.x_hat.push_back(observer.estimate(y));
    tr.x_hat_baseline.push_back(baseline.estimate(y));
    tr.e.push_back(tr.x_hat.back() - x);
    tr.V.push_back(supervisor.lyapunov());
    tr.s.push_back(supervisor.sector());
    tr.vertices.push_back(supervisor.vertices());
    const StateInterval r = hullInterval(tr.x_hat.back(), supervisor.vertices());
    const StateInterval b = hullInterval(tr.x_hat_baseline.back(), baseline_vertices.vertices());
    tr.x_lower.push_back(r.lower);
    tr.x_upper.push_back(r.upper);
    tr.x_lower_baseline.push_back(b.lower);
    tr.x_upper_baseline.push_back(b.upper);
    tr.residual.push_back(y - C * tr.x_hat.back());  // r = y - C x̂ = -C e
  };
  record(0.0);
  supervisor.decide();
  double t = 0.0;
  while (t < options.t_end - 1e-12) {
    const double h = std::min(options.dt, options.t_end - t);
    const double s = options.supervisor.enable_reset ? supervisor.flowToEvent(h) : (supervisor.flow(h), h);
    if (options.record) baseline_vertices.flow(s);
    w << signalAt(options.u, t, q, "u"), signalAt(options.v, t, m, "v");
    const Vector x = xi.head(n);
    reset_metrics.addFlow(t, observer.Z() - config.cuio.M * x, s);  // e = Z - M x
    base_metrics.addFlow(t, baseline.Z() - config.cuio.M * x, s);
    const DiscreteStep& step = joint.step(s);
    xi = step.Phi * xi + step.Gamma0 * w;
    observer.setZ(xi.segment(n, n));
    baseline.setZ(xi.tail(n));
    t += s;
    const SupervisorDecision d = supervisor.decide();
    if (d.reset) {
      record(t);  // the row before the jump
      result.resets.push_back(jumpTogether(observer, supervisor, C * xi.head(n)));  // at t = supervisor.time()
      xi.segment(n, n) = observer.Z();
      supervisor.decide();
    }
    record(t);
  }
  result.reset = {reset_metrics.l2Norm(), reset_metrics.settlingTime()};
  result.baseline = {base_metrics.l2Norm(), base_metrics.settlingTime()};
  return result;
}

}  // namespace reset_uio
