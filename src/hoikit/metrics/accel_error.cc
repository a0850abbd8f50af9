#include "hoikit/metrics/accel_error.h"

#include <cassert>
#include <limits>

namespace hoikit {

AccelErrorSummary AccelError(const std::vector<Eigen::Matrix3Xd>& gt,
                             const std::vector<Eigen::Matrix3Xd>& pred,
                             const std::vector<bool>& valid, double fps) {
  assert(gt.size() == pred.size());
  assert(valid.empty() || valid.size() == gt.size());
  AccelErrorSummary s;
  const std::size_t n = gt.size();
  if (n < 3) return s;
  const bool per_second = fps > 0.0;
  const double h = per_second ? 1.0 / fps : 1.0;
  s.per_frame.assign(n - 2, std::numeric_limits<double>::quiet_NaN());
  double sum = 0.0;
  for (std::size_t t = 0; t + 2 < n; ++t) {
    if (!valid.empty() && !(valid[t] && valid[t + 1] && valid[t + 2])) continue;
    Eigen::Matrix3Xd a_gt = gt[t] - 2.0 * gt[t + 1] + gt[t + 2];
    Eigen::Matrix3Xd a_pred = pred[t] - 2.0 * pred[t + 1] + pred[t + 2];
    if (per_second) {
      a_gt /= h * h;
      a_pred /= h * h;
    }
    const double e = (a_pred - a_gt).colwise().norm().mean();
    s.per_frame[t] = e;
    sum += e;
    ++s.count;
  }
  s.mean = s.count > 0 ? sum / s.count : 0.0;
  return s;
}

}  // namespace hoikit
