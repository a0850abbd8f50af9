#include "hoikit/core/error_stats.h"

#include <algorithm>
#include <cmath>

namespace hoikit {

ErrorStats ComputeErrorStats(std::vector<double> errors_px) {
  ErrorStats stats;
  stats.count = static_cast<int>(errors_px.size());
  if (errors_px.empty()) return stats;
  double sum = 0.0, sum_sq = 0.0;
  for (double e : errors_px) {
    sum += e;
    sum_sq += e * e;
    stats.max_px = std::max(stats.max_px, e);
  }
  const double n = static_cast<double>(errors_px.size());
  stats.mean_px = sum / n;
  stats.rms_px = std::sqrt(sum_sq / n);
  stats.std_px = std::sqrt(std::max(0.0, sum_sq / n - stats.mean_px * stats.mean_px));
  const std::size_t mid = errors_px.size() / 2;
  std::nth_element(errors_px.begin(), errors_px.begin() + mid, errors_px.end());
  stats.median_px = errors_px[mid];
  if (errors_px.size() % 2 == 0) {
    const double lower = *std::max_element(errors_px.begin(), errors_px.begin() + mid);
    stats.median_px = 0.5 * (stats.median_px + lower);
  }
  return stats;
}

}  // namespace hoikit
