// examples/common/error_stats.hpp — the figures every example reports: RMSE and max of a set of
// errors (ErrorStats), and order statistics of a sample of times (percentile, Quantiles).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace wolfpack::examples {

struct ErrorStats {
  std::size_t n = 0;
  double sum_sq = 0, max = 0;
  void add(double e) {
    ++n;
    sum_sq += e * e;
    max = std::max(max, e);
  }
  double rmse() const { return n ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0; }
};

/// The value of rank ⌊f·n⌋ (0-based, clamped to the last) of v; 0 for an empty v.
inline double percentile(std::vector<double> v, double f) {
  if (v.empty()) return 0;
  const auto k = std::min(v.size() - 1, static_cast<std::size_t>(f * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

struct Quantiles {
  std::size_t n = 0;
  double median = 0, p99 = 0, max = 0;
};
inline Quantiles quantiles(const std::vector<double>& v) {
  Quantiles q;
  q.n = v.size();
  if (v.empty()) return q;
  q.median = percentile(v, 0.5);
  q.p99 = percentile(v, 0.99);
  q.max = *std::max_element(v.begin(), v.end());
  return q;
}

}  // namespace wolfpack::examples
