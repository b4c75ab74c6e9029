#include "reset_uio/core/design/lmi_design.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "reset_uio/core/common/errors.h"
#include "core/common/fork_pool.h"
#include "core/design/lmi_sdp.h"
#include "reset_uio/core/common/number_text.h"
#include "reset_uio/core/observer/reset_observer.h"

namespace reset_uio {

// ---------------------------------------------------------------------------------------
// Grid and options

std::vector<LmiGridPoint> LmiGrid::points() const {
  std::vector<LmiGridPoint> out;
  out.reserve(size());
  for (double lf : lambda_f)
    for (double lj : lambda_j)
      for (double tj : tau_j) out.push_back({lf, lj, tj});
  return out;
}

LmiGrid defaultLmiGrid() {
  LmiGrid grid;
  for (int i = 0; i < 10; ++i) {
    grid.lambda_f.push_back(0.1 + 1.0 * i);
    grid.lambda_j.push_back(0.1 + 0.1 * i);
    grid.tau_j.push_back(1.0 + i);
  }
  return grid;
}

void LmiOptions::validate() const {
  if (!(margin >= 0.0) || !std::isfinite(margin))
    throw Error(ErrorKind::kConfig, "lmi/margin", "must be a finite number >= 0");
  if (!(objective_theta > 0.0 && objective_theta < 1.0))
    throw Error(ErrorKind::kConfig, "lmi/objective_theta", "must be in (0, 1)");
  if (sector_samples < 1)
    throw Error(ErrorKind::kConfig, "lmi/sector_samples", "must be >= 1");
  if (jobs < 1) throw Error(ErrorKind::kConfig, "jobs", "must be >= 1");
}

// ---------------------------------------------------------------------------------------
// Checks on a solution

namespace {

double minEig(const Matrix& S) {
  return Eigen::SelfAdjointEigenSolver<Matrix>(0.5 * (S + S.transpose()), Eigen::EigenvaluesOnly)
      .eigenvalues()
      .minCoeff();
}
double maxEig(const Matrix& S) {
  return Eigen::SelfAdjointEigenSolver<Matrix>(0.5 * (S + S.transpose()), Eigen::EigenvaluesOnly)
      .eigenvalues()
      .maxCoeff();
}

}  // namespace

Stab3Result bestStab3(const Matrix& H, const Matrix& F) {
  const Matrix HFH = H.transpose() * F * H;
  auto f = [&](double tau) { return minEig(HFH + tau * F); };  // (LMI-stab3), concave in τ_w
  double hi = 1.0;
  while (hi < 1e8 && f(2.0 * hi) >= f(hi)) hi *= 2.0;
  double lo = 1e-9;
  hi *= 2.0;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  double fa = f(a), fb = f(b);
  for (int it = 0; it < 200 && hi - lo > 1e-10 * (1.0 + hi); ++it) {
    if (fa < fb) {
      lo = a;
      a = b;
      fa = fb;
      b = lo + g * (hi - lo);
      fb = f(b);
    } else {
      hi = b;
      b = a;
      fb = fa;
      a = hi - g * (hi - lo);
      fa = f(a);
    }
  }
  Stab3Result result;
  result.tau_w = 0.5 * (lo + hi);
  result.lambda_min = f(result.tau_w);
  const double normH = H.operatorNorm();
  result.tolerance = 1e-6 * F.operatorNorm() * std::max(1.0, normH * normH);
  result.holds = result.lambda_min > result.tolerance;
  result.marginal = !result.holds && result.lambda_min >= -result.tolerance;
  return result;
}

namespace {

// Isotropic Gaussian columns: their directions are uniform on the unit sphere.
Matrix sphereSamples(long n, int samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Matrix S(n, samples);
  for (long k = 0; k < S.cols(); ++k)
    for (long i = 0; i < n; ++i) S(i, k) = normal(rng);
  return S;
}

// The jump set eᵀFe ≤ 0 is a cone, so the share of directions is that of the samples.
double sectorShare(const Matrix& F, const Matrix& samples) {
  if (samples.cols() == 0) return 0.0;
  const Eigen::RowVectorXd q = (F * samples).cwiseProduct(samples).colwise().sum();
  return static_cast<double>((q.array() <= 0.0).count()) / static_cast<double>(samples.cols());
}

}  // namespace

double sectorShare(const Matrix& F, int samples, std::uint64_t seed) {
  return sectorShare(F, sphereSamples(F.rows(), samples, seed));
}

bool isIndefinite(const Matrix& F) {
  const Vector ev = Eigen::SelfAdjointEigenSolver<Matrix>(0.5 * (F + F.transpose()),
                                                          Eigen::EigenvaluesOnly).eigenvalues();
  const double tol = 1e-12 * std::max(1.0, ev.cwiseAbs().maxCoeff());
  return ev.minCoeff() < -tol && ev.maxCoeff() > tol;
}

Theorem1Margins theorem1Margins(const Matrix& N, const Matrix& P, const Matrix& F,
                                const Matrix& H, const LmiGridPoint& pt) {
  const long n = N.rows();
  Theorem1Margins m;
  m.lmi1 = -maxEig(N.transpose() * P + P * N + pt.lambda_f * P + F);  // (LMI-stab1)
  Matrix L2(2 * n, 2 * n);                                            // (LMI-stab2), Q - QM + PM = PH
  L2 << pt.lambda_j * P + pt.tau_j * F, (P * H).transpose(), P * H, P;
  m.lmi2 = minEig(L2);
  m.p = minEig(P);
  const double p_max = maxEig(P);
  m.p_ratio = p_max > 0.0 ? m.p / p_max : 0.0;
  return m;
}

Theorem1Margins theorem1MarginsDiscrete(const std::vector<Matrix>& N_samples,
                                        const std::vector<double>& periods, const Matrix& P,
                                        const Matrix& F, const Matrix& H, const LmiGridPoint& pt) {
  Theorem1Margins m = theorem1Margins(P, P, F, H, pt);  // lmi2, p; lmi1 replaced below
  m.lmi1 = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < N_samples.size() && i < periods.size(); ++i) {
    const Matrix& N = N_samples[i];
    const double rho = std::exp(-pt.lambda_f * periods[i]);                 // ρ_i = e^{-λ_f h_i}
    m.lmi1 = std::min(m.lmi1, minEig(rho * P - periods[i] * F - N.transpose() * P * N));  // (LMI-stab1_d)
  }
  return m;
}

Theorem1Margins theorem1Margins(const Theorem1Data& d, const Matrix& P, const Matrix& F,
                                const Matrix& H, const LmiGridPoint& pt) {
  return d.discrete() ? theorem1MarginsDiscrete(d.N_samples, d.periods, P, F, H, pt)
                      : theorem1Margins(d.N, P, F, H, pt);
}

std::vector<double> jitterPeriods(double h, double jitter, int inner) {
  if (!(h > 0.0) || !std::isfinite(h)) throw Error(ErrorKind::kConfig, "h", "must be finite and > 0");
  if (!(jitter >= 0.0 && jitter < 1.0)) throw Error(ErrorKind::kConfig, "jitter", "must be in [0, 1)");
  if (inner < 0) throw Error(ErrorKind::kConfig, "inner", "must be >= 0");
  if (jitter == 0.0) return {h};
  const double lo = h * (1.0 - jitter), hi = h * (1.0 + jitter);
  std::vector<double> out;
  for (int i = 0; i <= inner + 1; ++i) out.push_back(lo + (hi - lo) * i / (inner + 1));
  out.back() = hi;
  return out;
}

JitterCertificate jitterCertificateGap(const Matrix& A, const Matrix& M,
                                       const std::vector<Matrix>& N_samples,
                                       const std::vector<double>& periods, const Matrix& P,
                                       const Matrix& F, double lambda_f) {
  if (N_samples.empty() || N_samples.size() != periods.size())
    throw Error(ErrorKind::kSize, "N_samples", "needs one N per period, at least one");
  for (size_t i = 1; i < periods.size(); ++i)
    if (!(periods[i] > periods[i - 1])) throw Error(ErrorKind::kConfig, "periods", "must be ascending");
  auto W = [&](size_t i) {  // W(h_i) = ρ_i P - h_i F - N_iᵀPN_i
    return minEig(std::exp(-lambda_f * periods[i]) * P - periods[i] * F -
                  N_samples[i].transpose() * P * N_samples[i]);
  };
  const double normA = A.operatorNorm(), normM = M.operatorNorm(), normP = P.operatorNorm();
  const double normF = F.operatorNorm();
  const double growth = normM * normA * std::exp(normA * periods.back());  // ‖M‖‖A‖e^{‖A‖h_max}
  JitterCertificate c;
  std::vector<double> margin(periods.size());
  for (size_t i = 0; i < periods.size(); ++i) margin[i] = W(i);
  c.grid_margin = *std::min_element(margin.begin(), margin.end());
  c.worst_gap = c.grid_margin;
  for (size_t i = 0; i + 1 < periods.size(); ++i) {
    // Each h of the gap is within δ/2 of one end: bound W there from that end.
    const double half = 0.5 * (periods[i + 1] - periods[i]);
    const double delta = growth * half;                                   // ‖N(h) - N(h_end)‖₂ ≤ Δ
    const double drho = lambda_f * std::exp(-lambda_f * periods[i]) * half;  // |ρ(h) - ρ(h_end)|
    auto remainder = [&](size_t end) {
      return 2.0 * (P * N_samples[end]).operatorNorm() * delta + normP * delta * delta + drho * normP +
             half * normF;  // |h - h_end| ‖F‖
    };
    const double ra = remainder(i), rb = remainder(i + 1);
    c.remainder_bound = std::max({c.remainder_bound, ra, rb});
    c.worst_gap = std::min({c.worst_gap, margin[i] - ra, margin[i + 1] - rb});
  }
  c.covered = c.worst_gap > 0.0;
  return c;
}

std::string certificationIssue(const Theorem1Margins& m, double t, double margin) {
  const auto num = formatShort;
  if (!(t > margin)) return "SDP margin t = " + num(t) + " <= lmi/margin " + num(margin);
  if (!(m.lmi1 > 0.0)) return "LMI-stab1 re-check fails (margin " + num(m.lmi1) + ")";
  if (!(m.lmi2 > 0.0)) return "LMI-stab2 re-check fails (margin " + num(m.lmi2) + ")";
  if (!(m.p > 0.0)) return "P is not positive definite (min eig " + num(m.p) + ")";
  if (!(m.p_ratio >= kMinPConditionRatio))
    return "P is nearly singular: lambda_min(P)/lambda_max(P) = " + num(m.p_ratio) + " < " +
           num(kMinPConditionRatio) + ", the eigenvalue re-check is at rounding level";
  return "";
}

void Theorem1Data::validate() const {
  const long n = N.rows();
  if (n < 1 || N.cols() != n) throw Error(ErrorKind::kSize, "N", "must be square and non-empty");
  requireShape(M, n, n, "M");
  if (E.rows() != n || E.cols() < 1) throw Error(ErrorKind::kSize, "E", "must be n x p with n = " + std::to_string(n));
  requireShape(C, E.cols(), n, "C");
  requireFinite(N, "N");
  requireFinite(M, "M");
  requireFinite(E, "E");
  requireFinite(C, "C");
  if (discrete()) {
    if (N_samples.size() != periods.size() || N_samples.empty())
      throw Error(ErrorKind::kSize, "N_samples", "needs one N per entry of periods (" +
                                                     std::to_string(periods.size()) + "), got " +
                                                     std::to_string(N_samples.size()));
    if (!isSchur(N)) throw Error(ErrorKind::kNotHurwitz, "N", "the discrete N = M*Phi - K*C must be Schur for Theorem 1");
    for (size_t i = 0; i < N_samples.size(); ++i) {
      const std::string name = "N_samples[" + std::to_string(i) + "]";
      requireShape(N_samples[i], n, n, name);
      requireFinite(N_samples[i], name);
      if (!isSchur(N_samples[i]))
        throw Error(ErrorKind::kNotHurwitz, name,
                    "is not Schur (spectral radius " + formatShort(spectralRadius(N_samples[i])) + ")");
      if (!(periods[i] > 0.0) || !std::isfinite(periods[i]))
        throw Error(ErrorKind::kConfig, "periods[" + std::to_string(i) + "]", "must be finite and > 0");
    }
  } else if (!isHurwitz(N)) {
    throw Error(ErrorKind::kNotHurwitz, "N", "N = MA - KC must be Hurwitz for Theorem 1");
  }
  if (numericalRank(E) != E.cols())
    throw Error(ErrorKind::kRank, "E", "must have full column rank so that Q = R E+ recovers R = QE");
}

// ---------------------------------------------------------------------------------------
// One grid point: the SDP (lmi_sdp.h) and the checks of its solution

namespace {

struct RawSolution {
  Theorem1Sdp sdp;        // status, y, t* and whether the objective's solve was used
  bool implied = false;   // not solved: a smaller λ_f with the same (λ_j, τ_j) already failed
  double t_bound = 0.0;   // then t ≤ this (the failed point's margin)
};

RawSolution solveRaw(const Theorem1Data& d, const LmiGridPoint& pt, const LmiOptions& o) {
  return {solveTheorem1Sdp(d, pt, o)};
}

LmiSolution finish(const Theorem1Data& d, const LmiGridPoint& pt, const LmiOptions& o,
                   const RawSolution& raw, const Matrix& sphere) {
  LmiSolution s;
  s.point = pt;
  s.status = raw.sdp.status;
  s.objective = o.objective;
  if (raw.implied) {
    s.implied = true;
    s.t = s.t_max = raw.t_bound;
    s.reason = "implied infeasible: a smaller lambda_f with the same (lambda_j, tau_j) failed";
    return s;
  }
  const Vector& y = raw.sdp.y;
  const bool usable = s.status == SdpStatus::kSolved || s.status == SdpStatus::kReducedAccuracy;
  if (!usable || y.size() == 0) {
    s.reason = std::string("SDP returned no usable solution (status ") + toString(s.status) + ")";
    return s;
  }
  const Theorem1Layout L = theorem1Layout(d);
  const long n = L.n;
  const auto P_basis = traceFreeBasis(n), S_basis = symmetricBasis(n);
  s.P = Matrix::Identity(n, n) / n;
  for (long k = 0; k < L.nP(); ++k) s.P += y(k) * P_basis[k];
  s.F = Matrix::Zero(n, n);
  for (long k = 0; k < L.nF(); ++k) s.F += y(L.offF() + k) * S_basis[k];
  s.R = Matrix(n, L.p);
  for (long i = 0; i < n; ++i)
    for (long j = 0; j < L.p; ++j) s.R(i, j) = y(L.offR() + i * L.p + j);
  s.t = y(L.t());
  s.t_max = raw.sdp.t_max;
  s.objective_applied = raw.sdp.objective_applied;
  s.Q = s.R * d.E.completeOrthogonalDecomposition().pseudoInverse();  // Q = R E⁺
  s.A_R = s.P.llt().solve(s.Q);                                        // A_R = P⁻¹Q
  s.H = jumpMatrixH(s.A_R, d.M);                                       // (error-dynamic)
  s.margins = theorem1Margins(d, s.P, s.F, s.H, pt);
  s.reason = certificationIssue(s.margins, s.t, o.margin);
  s.feasible = s.reason.empty();
  s.f_indefinite = isIndefinite(s.F);
  s.stab3 = bestStab3(s.H, s.F);
  s.sector_share = sectorShare(s.F, sphere);
  s.objective_value = lmiObjectiveValue(o.objective, s);
  return s;
}

// Never throws: malformed data or a solver exception makes a failed point, as in a worker.
RawSolution solvePoint(const Theorem1Data& d, const LmiGridPoint& pt, const LmiOptions& o) {
  try {
    return solveRaw(d, pt, o);
  } catch (...) {
    return {};  // status kFailed
  }
}

// Chains: for each (λ_j, τ_j), the indices (in LmiGrid::points() order) in ascending λ_f.
// The best margin t can only fall as λ_f grows (λ_f P with P > 0 only tightens
// LMI-stab1), so once a chain fails (usable solution with t ≤ margin) the rest of it is
// infeasible without solving.
std::vector<std::vector<size_t>> lambdaFChains(const LmiGrid& grid) {
  const size_t nf = grid.lambda_f.size(), nj = grid.lambda_j.size(), nt = grid.tau_j.size();
  std::vector<size_t> f_order(nf);
  for (size_t i = 0; i < nf; ++i) f_order[i] = i;
  std::stable_sort(f_order.begin(), f_order.end(),
                   [&](size_t a, size_t b) { return grid.lambda_f[a] < grid.lambda_f[b]; });
  std::vector<std::vector<size_t>> chains;
  for (size_t j = 0; j < nj; ++j)
    for (size_t k = 0; k < nt; ++k) {
      std::vector<size_t> chain;
      for (size_t i : f_order) chain.push_back((i * nj + j) * nt + k);
      chains.push_back(chain);
    }
  return chains;
}

using EmitPoint = std::function<void(size_t index, const RawSolution& raw)>;

void solveChain(const Theorem1Data& d, const std::vector<LmiGridPoint>& points,
                const std::vector<size_t>& chain, const LmiOptions& o, const EmitPoint& emit) {
  const Theorem1Layout layout = theorem1Layout(d);
  bool failed = false;
  double bound = 0.0;
  for (size_t i : chain) {
    RawSolution r;
    if (failed && o.skip_implied) {
      r.implied = true;
      r.t_bound = bound;
    } else {
      r = solvePoint(d, points[i], o);
      const Theorem1Sdp& sdp = r.sdp;
      const bool usable = sdp.status == SdpStatus::kSolved || sdp.status == SdpStatus::kReducedAccuracy;
      if (usable && sdp.y.size() == layout.size() && sdp.t_max <= o.margin) {  // t* decides, not t
        failed = true;
        bound = sdp.t_max;
      }
    }
    emit(i, r);
  }
}

// A point's result as a fork-pool record of m + 6 doubles: index, status, implied, t_bound,
// t*, objective_applied, y.
constexpr size_t kRecordHeader = 6;

void fillRecord(Record& record, size_t index, const RawSolution& r, long m) {
  record.assign(kRecordHeader + static_cast<size_t>(m), 0.0);
  record[0] = static_cast<double>(index);
  record[1] = static_cast<int>(r.sdp.status);
  record[2] = r.implied ? 1.0 : 0.0;
  record[3] = r.t_bound;
  record[4] = r.sdp.t_max;
  record[5] = r.sdp.objective_applied ? 1.0 : 0.0;
  for (long k = 0; k < r.sdp.y.size() && k < m; ++k) record[kRecordHeader + k] = r.sdp.y(k);
}

RawSolution fromRecord(const Record& record, long m) {
  RawSolution r;
  r.sdp.status = static_cast<SdpStatus>(static_cast<int>(record[1]));
  r.implied = record[2] != 0.0;
  r.t_bound = record[3];
  r.sdp.t_max = record[4];
  r.sdp.objective_applied = record[5] != 0.0;
  if (!r.implied) r.sdp.y = Eigen::Map<const Vector>(record.data() + kRecordHeader, m);
  return r;
}

}  // namespace

LmiSolution solveTheorem1(const Theorem1Data& data, const LmiGridPoint& point,
                          const LmiOptions& options) {
  data.validate();
  options.validate();
  return finish(data, point, options, solveRaw(data, point, options),
                sphereSamples(data.N.rows(), options.sector_samples, options.sector_seed));
}

std::vector<LmiSolution> solveGrid(const Theorem1Data& data, const LmiGrid& grid,
                                   const LmiOptions& options, const GridProgress& progress) {
  data.validate();
  options.validate();
  const std::vector<LmiGridPoint> points = grid.points();
  if (points.empty())
    throw Error(ErrorKind::kConfig, "lmi/grid", "has zero points (every axis needs at least one value)");
  const size_t total = points.size();
  const long m = theorem1Layout(data).size();
  const std::vector<std::vector<size_t>> chains = lambdaFChains(grid);

  std::vector<RawSolution> raw(total);
  std::vector<bool> have(total, false);
  size_t done = 0;
  auto store = [&](size_t i, const RawSolution& r) {
    if (i >= total || have[i]) return;
    raw[i] = r;
    have[i] = true;
    ++done;
    if (progress) progress(done, total);
  };
  // The chains over options.jobs processes (fork_pool.h: CSDP cannot run twice in one process).
  ForkPoolJob job;
  job.tasks = chains.size();
  job.jobs = options.jobs;
  job.record_length = kRecordHeader + static_cast<size_t>(m);
  // One record buffer per process, allocated at its first point and reused.
  Record buffer;
  job.run = [&](size_t c, const EmitRecord& emit) {
    solveChain(data, points, chains[c], options, [&](size_t i, const RawSolution& r) {
      fillRecord(buffer, i, r, m);
      emit(buffer);
    });
  };
  job.receive = [&](const Record& record) {
    store(static_cast<size_t>(record[0]), fromRecord(record, m));
  };
  runForkPool(job);
  // Anything a worker did not deliver (it died, or never started) is solved here.
  for (size_t i = 0; i < total; ++i)
    if (!have[i]) store(i, solvePoint(data, points[i], options));
  std::vector<LmiSolution> out;
  out.reserve(total);
  const Matrix sphere = sphereSamples(data.N.rows(), options.sector_samples, options.sector_seed);
  for (size_t i = 0; i < total; ++i) out.push_back(finish(data, points[i], options, raw[i], sphere));
  return out;
}

}  // namespace reset_uio
