#include "core/numerics/event_location.h"

#include <boost/math/tools/toms748_solve.hpp>
#include <cstdint>
#include <limits>

namespace reset_uio {

double signedMargin(bool holds, double g) {
  constexpr double tiny = std::numeric_limits<double>::min();
  if (holds) return g < 0.0 ? g : -tiny;
  return g > 0.0 ? g : tiny;  // NaN > 0 is false: tiny
}

double locateSwitch(const std::function<double(double)>& m, double a, double b, double m_a,
                    double m_b, double tol) {
  if (m_a < 0.0) return a;
  if (!(m_b < 0.0)) return b;
  // TOMS 748 keeps m(lo) ≥ 0 > m(hi) (m is never 0, so the bracket keeps its end signs).
  // Its iteration cap only guards a pathological m; bisection finishes the bracket then.
  std::uintmax_t iterations = 100;
  const auto narrow = [tol](double lo, double hi) { return hi - lo <= tol; };
  auto [lo, hi] = boost::math::tools::toms748_solve(m, a, b, m_a, m_b, narrow, iterations);
  while (hi - lo > tol) {
    const double mid = 0.5 * (lo + hi);
    (m(mid) < 0.0 ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace reset_uio
