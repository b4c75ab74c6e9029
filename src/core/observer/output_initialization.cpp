#include "reset_uio/core/observer/output_initialization.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <Eigen/Dense>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

namespace {

constexpr double kRankThreshold = 1e-10;  // relative pivot threshold of the rank decisions
constexpr double kRelTol = 1e-9;          // feasibility / duplicate tolerance, relative to `scale`

// One constraint family lo ≤ a x ≤ hi: a box axis (a = e_i) or an output (a = C_j).
struct Face {
  Eigen::RowVectorXd a;
  double lo, hi;
  bool equality;  // lo = hi: always active (a pinned axis, or an output with δ_j = 0)
};

std::vector<Face> facesOf(const Matrix& C, const InitialBox& box, const Vector& y0, const Vector& delta) {
  const long n = box.lower.size();
  std::vector<Face> faces;
  for (long i = 0; i < n; ++i) {
    Face f{Eigen::RowVectorXd::Unit(n, i), box.lower(i), box.upper(i), box.lower(i) == box.upper(i)};
    faces.push_back(f);
  }
  for (long j = 0; j < C.rows(); ++j)
    faces.push_back({C.row(j), y0(j) - delta(j), y0(j) + delta(j), delta(j) == 0.0});
  return faces;
}

// Independent rows among the equalities (pivoted QR of their transpose) and the usable
// inequality faces (a ≠ 0: a zero row of C is only ever checked, never active).
struct Structure {
  std::vector<long> equalities, inequalities;
  long k = 0;  // inequality faces to choose: n - rank(equalities)
};

Structure structureOf(const std::vector<Face>& faces, long n) {
  Structure s;
  std::vector<long> eq;
  for (long f = 0; f < static_cast<long>(faces.size()); ++f) {
    if (faces[f].equality) eq.push_back(f);
    else if (faces[f].a.cwiseAbs().maxCoeff() > 0.0) s.inequalities.push_back(f);
  }
  long rank = 0;
  if (!eq.empty()) {
    Matrix E(n, static_cast<long>(eq.size()));
    for (size_t c = 0; c < eq.size(); ++c) E.col(static_cast<long>(c)) = faces[eq[c]].a.transpose();
    Eigen::ColPivHouseholderQR<Matrix> qr(E);
    qr.setThreshold(kRankThreshold);
    rank = qr.rank();
    for (long c = 0; c < rank; ++c) s.equalities.push_back(eq[qr.colsPermutation().indices()(c)]);
  }
  s.k = n - rank;
  return s;
}

double binomial(long F, long k) {
  if (k < 0 || k > F) return 0.0;
  double b = 1.0;
  for (long i = 1; i <= k; ++i) b = b * static_cast<double>(F - k + i) / static_cast<double>(i);
  return std::round(b);
}

long rankOf(const Matrix& rows) {
  if (rows.rows() == 0) return 0;
  Eigen::ColPivHouseholderQR<Matrix> qr(rows);
  qr.setThreshold(kRankThreshold);
  return qr.rank();
}

std::string vectorText(const Vector& v) {
  std::ostringstream out;
  out << "[";
  for (long i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v(i);
  out << "]";
  return out.str();
}

Vector clipToBox(const Vector& x, const InitialBox& box) {
  return x.cwiseMax(box.lower).cwiseMin(box.upper);
}

// c + C⁺ (y(0) - C c): the least-norm correction of the box centre c (complete orthogonal decomposition)
Vector leastNormEstimate(const Matrix& C, const InitialBox& box, const Vector& y0) {
  const Vector c = 0.5 * (box.lower + box.upper);
  if (C.rows() == 0) return c;
  return c + C.completeOrthogonalDecomposition().solve(y0 - C * c);
}

}  // namespace

const char* toString(InitialEstimate mode) {
  return mode == InitialEstimate::kFromOutput ? "from_output" : "given";
}

void validateSlabK(double slab_k) {
  if (!(std::isfinite(slab_k) && slab_k >= 0.0))
    throw Error(ErrorKind::kConfig, "slab_k", "must be a finite number >= 0 (delta = slab_k * noise_sigma)");
}

InitialVertexSet initialFromEstimate(const Vector& x_hat0, const InitialBox& box, const std::string& field) {
  InitialVertexSet set;
  set.vertices = box.vertices(field);
  if (x_hat0.size() != set.vertices.rows())
    throw Error(ErrorKind::kSize, "x_hat0", "must have " + std::to_string(set.vertices.rows()) + " entries");
  requireFinite(x_hat0, "x_hat0");
  set.x_hat0 = x_hat0;
  // Box edges: corners that differ in exactly one (free) coordinate.
  for (long i = 0; i < set.vertices.cols(); ++i)
    for (long j = i + 1; j < set.vertices.cols(); ++j)
      if (((set.vertices.col(i) - set.vertices.col(j)).array() != 0.0).count() == 1) set.edges.emplace_back(i, j);
  return set;
}

double outputActiveSets(const Matrix& C, const InitialBox& box, const Vector& delta) {
  box.validate(box.lower.size(), "initial_state_box");
  const long n = box.lower.size();
  requireShape(C, C.rows(), n, "C");
  requireFinite(C, "C");
  requireShape(delta, C.rows(), 1, "delta");
  if (!(delta.allFinite() && (delta.array() >= 0.0).all()))
    throw Error(ErrorKind::kConfig, "delta", "must be finite and >= 0 (slab_k * noise_sigma per output)");
  box.vertexCount("initial_state_box");  // the fallback needs the corners
  const Structure s = structureOf(facesOf(C, box, Vector::Zero(C.rows()), delta), n);
  const long F = static_cast<long>(s.inequalities.size());
  const double count = binomial(F, s.k) * std::ldexp(1.0, static_cast<int>(s.k));
  if (count > kMaxActiveSets) {
    std::ostringstream reason;
    reason << std::fixed << std::setprecision(0) << "from_output: the vertices of the box cut by the measurement slab need C(" << F << ", "
           << s.k << ") * 2^" << s.k << " = " << count << " active sets, more than the limit "
           << kMaxActiveSets << " (kMaxActiveSets); pin measured states in initial_state_box, "
           << "use noise_sigma 0 (the face through y(0)) or give x_hat0 as a list";
    throw Error(ErrorKind::kConfig, "x_hat0", reason.str());
  }
  return count;
}

InitialVertexSet initialFromOutput(const Matrix& C, const InitialBox& box, const Vector& y0,
                                   const Vector& delta) {
  outputActiveSets(C, box, delta);
  const long n = box.lower.size(), p = C.rows();
  requireShape(y0, p, 1, "y0");
  requireFinite(y0, "y0");
  const std::vector<Face> faces = facesOf(C, box, y0, delta);
  const Structure s = structureOf(faces, n);
  const double scale = std::max({1.0, box.lower.lpNorm<Eigen::Infinity>(), box.upper.lpNorm<Eigen::Infinity>(),
                                 p ? y0.lpNorm<Eigen::Infinity>() : 0.0, p ? delta.lpNorm<Eigen::Infinity>() : 0.0});
  const auto tolOf = [&](const Face& f) { return kRelTol * scale * std::max(1.0, f.a.lpNorm<1>()); };
  const auto feasible = [&](const Vector& x) {
    for (const Face& f : faces) {
      const double ax = f.a * x, tol = tolOf(f);
      if (ax < f.lo - tol || ax > f.hi + tol) return false;
    }
    return true;
  };

  // Enumerate: the independent equalities plus k inequality faces, each at lo or hi.
  std::vector<Vector> points;
  const long F = static_cast<long>(s.inequalities.size()), r = static_cast<long>(s.equalities.size());
  std::vector<long> pick(static_cast<size_t>(s.k));
  for (long i = 0; i < s.k; ++i) pick[static_cast<size_t>(i)] = i;
  Matrix A(n, n);
  Vector b(n);
  for (long i = 0; i < r; ++i) {
    A.row(i) = faces[s.equalities[i]].a;
    b(i) = faces[s.equalities[i]].lo;
  }
  for (bool more = s.k <= F; more;) {
    for (long i = 0; i < s.k; ++i) A.row(r + i) = faces[s.inequalities[pick[i]]].a;
    Eigen::FullPivLU<Matrix> lu(A);
    lu.setThreshold(kRankThreshold);
    if (lu.isInvertible()) {
      for (long sides = 0; sides < (1L << s.k); ++sides) {
        for (long i = 0; i < s.k; ++i) {
          const Face& f = faces[s.inequalities[pick[i]]];
          b(r + i) = (sides >> i) & 1 ? f.hi : f.lo;
        }
        const Vector x = lu.solve(b);
        if (!x.allFinite() || !feasible(x)) continue;
        const bool seen = std::any_of(points.begin(), points.end(), [&](const Vector& v) {
          return (v - x).lpNorm<Eigen::Infinity>() <= kRelTol * scale;
        });
        if (!seen) points.push_back(x);
      }
    }
    // next k-combination of 0..F-1 (lexicographic)
    long i = s.k - 1;
    while (i >= 0 && pick[i] == F - s.k + i) --i;
    if (i < 0) break;
    ++pick[i];
    for (long j = i + 1; j < s.k; ++j) pick[j] = pick[j - 1] + 1;
  }

  const Vector x_ls = leastNormEstimate(C, box, y0);

  InitialVertexSet set;
  if (points.empty()) {  // P is empty: the box corners, x̂(0) clipped into the box
    set = initialFromEstimate(clipToBox(x_ls, box), box);
    set.fallback = true;
    std::ostringstream note;
    note << "x_hat0 from_output: y(0) = " << vectorText(y0) << " is inconsistent with initial_state_box "
         << "(no x in the box has |C x - y(0)| <= delta = " << vectorText(delta)
         << "); the vertices are the box corners, x_hat(0) = " << vectorText(set.x_hat0);
    set.note = note.str();
    return set;
  }
  set.vertices.resize(n, static_cast<long>(points.size()));
  for (size_t v = 0; v < points.size(); ++v) set.vertices.col(static_cast<long>(v)) = points[v];
  if (feasible(x_ls)) {
    set.x_hat0 = x_ls;
  } else {
    set.moved = true;
    const Vector clipped = clipToBox(x_ls, box);
    set.x_hat0 = feasible(clipped) ? clipped : Vector(set.vertices.rowwise().mean());  // the mean lies in P
    std::ostringstream note;
    note << "x_hat0 from_output: c + C^+ (y(0) - C c) = " << vectorText(x_ls) << " is outside the box cut by "
         << "the measurement slab; x_hat(0) = " << vectorText(set.x_hat0)
         << (feasible(clipped) ? " (clipped to the box)" : " (the mean of the vertices)");
    set.note = note.str();
  }
  // Edges: two vertices are adjacent iff the constraints active at both have rank n - 1
  // (the smallest face holding both is then one-dimensional).
  std::vector<std::vector<long>> active(points.size());  // face index, or -(index + 1) for the hi side
  for (size_t v = 0; v < points.size(); ++v)
    for (long f = 0; f < static_cast<long>(faces.size()); ++f) {
      const double ax = faces[f].a * points[v], tol = tolOf(faces[f]);
      if (faces[f].equality || std::abs(ax - faces[f].lo) <= tol) active[v].push_back(f);
      if (!faces[f].equality && std::abs(ax - faces[f].hi) <= tol) active[v].push_back(-(f + 1));
    }
  for (auto& list : active) std::sort(list.begin(), list.end());  // for set_intersection
  for (size_t i = 0; i < points.size(); ++i)
    for (size_t j = i + 1; j < points.size(); ++j) {
      std::vector<long> common;
      std::set_intersection(active[i].begin(), active[i].end(), active[j].begin(), active[j].end(),
                            std::back_inserter(common));
      Matrix rows(static_cast<long>(common.size()), n);
      for (size_t k = 0; k < common.size(); ++k)
        rows.row(static_cast<long>(k)) = faces[common[k] >= 0 ? common[k] : -common[k] - 1].a;
      if (rankOf(rows) == n - 1) set.edges.emplace_back(static_cast<long>(i), static_cast<long>(j));
    }
  return set;
}

InitialVertexSet initialFromOutputUnknownNoise(const Matrix& C, const InitialBox& box, const Vector& y0) {
  box.validate(box.lower.size(), "initial_state_box");
  requireShape(C, C.rows(), box.lower.size(), "C");
  requireFinite(C, "C");
  requireShape(y0, C.rows(), 1, "y0");
  requireFinite(y0, "y0");
  const Vector x_ls = leastNormEstimate(C, box, y0);
  InitialVertexSet set = initialFromEstimate(clipToBox(x_ls, box), box);
  set.moved = !(set.x_hat0.array() == x_ls.array()).all();
  set.note = "x_hat0 from_output: sigma not estimated yet (noise_sigma auto), the vertices are the box corners";
  if (set.moved) set.note += ", c + C^+ (y(0) - C c) = " + vectorText(x_ls) + " clipped to the box";
  return set;
}

InitialVertexSet initialVertexSet(InitialEstimate mode, const Vector& x_hat0, const InitialBox& box,
                                  const Matrix& C, const Vector& y0, double slab_k, double sigma) {
  if (mode == InitialEstimate::kGiven) return initialFromEstimate(x_hat0, box);
  validateSlabK(slab_k);
  return initialFromOutput(C, box, y0, Vector::Constant(C.rows(), slab_k * sigma));
}

}  // namespace reset_uio
