#include "hoikit/core/error_stats.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "hoikit/core/median.h"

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
  stats.median_px = Median(std::move(errors_px));
  return stats;
}

}  // namespace hoikit
