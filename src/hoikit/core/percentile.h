// Percentiles of samples by selection (std::nth_element), as median.h does medians.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace hoikit {

// The p-th percentile of `values` (p in [0, 100]) by the nearest-rank rule: the
// element of rank ceil(p / 100 · n), counted from 1, so always one of the values; 0
// when `values` is empty. Latency summaries use it.
inline double Percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  const double n = static_cast<double>(values.size());
  const double rank = std::clamp(std::ceil(p / 100.0 * n), 1.0, n);
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(rank) - 1;
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

}  // namespace hoikit
