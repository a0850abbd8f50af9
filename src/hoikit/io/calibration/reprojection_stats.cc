#include "hoikit/io/calibration/reprojection_stats.h"

#include <algorithm>
#include <cmath>

namespace hoikit {

ReprojectionStats ComputeReprojectionStats(std::vector<double> errors_px) {
  ReprojectionStats s;
  if (errors_px.empty()) return s;
  const double n = static_cast<double>(errors_px.size());
  double sum = 0.0, sum_sq = 0.0;
  for (double e : errors_px) {
    sum += e;
    sum_sq += e * e;
    s.max_px = std::max(s.max_px, e);
  }
  s.mean_px = sum / n;
  s.rms_px = std::sqrt(sum_sq / n);
  double sum_dev_sq = 0.0;  // two passes: no cancellation for small spreads
  for (double e : errors_px) sum_dev_sq += (e - s.mean_px) * (e - s.mean_px);
  s.std_px = std::sqrt(sum_dev_sq / n);
  const std::size_t mid = errors_px.size() / 2;
  std::nth_element(errors_px.begin(), errors_px.begin() + mid, errors_px.end());
  s.median_px = errors_px[mid];
  if (errors_px.size() % 2 == 0) {
    s.median_px = 0.5 * (s.median_px +
                         *std::max_element(errors_px.begin(), errors_px.begin() + mid));
  }
  s.num_corners = static_cast<int>(errors_px.size());
  return s;
}

}  // namespace hoikit
