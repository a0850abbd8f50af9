// Medians of samples, by selection (std::nth_element, linear time), not sorting.
#pragma once

#include <algorithm>
#include <cassert>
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

}  // namespace hoikit
