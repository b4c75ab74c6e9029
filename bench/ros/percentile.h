#pragma once
// The q-quantile (0..1, nearest rank) of a sample, NaN when empty: latency p50/p99 of the benches.
#include <algorithm>
#include <cmath>
#include <vector>

inline double pct(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(i), v.end());
  return v[i];
}
