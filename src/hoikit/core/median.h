// Medians of samples, by selection (std::nth_element, linear time), not sorting.
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <vector>

namespace hoikit {

// The element of rank n / 2 of `values` (n = values.size() >= 1): the median for an odd
// count, the upper of the two middle values for an even one. Robust scales (MAD,
// Rayleigh medians) and frame periods use it.
template <typename T>
T UpperMedian(std::vector<T> values) {
  assert(!values.empty());
  const auto middle = values.begin() + values.size() / 2;
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// The median of `values`: the middle value for an odd count, the mean of the two
// middle values for an even one; 0 when `values` is empty.
inline double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  const double upper = values[mid];
  if (values.size() % 2 != 0) return upper;
  return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + mid));
}

// The p-th percentile of `values` (p in [0, 100]) by the nearest-rank rule: the
// element of rank ceil(p / 100 · n), counted from 1, so always one of the values; 0
// when `values` is empty. Latency summaries use it (median = Percentile(v, 50) for an
// odd count).
inline double Percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  const double n = static_cast<double>(values.size());
  const double rank = std::clamp(std::ceil(p / 100.0 * n), 1.0, n);
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(rank) - 1;
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

}  // namespace hoikit
