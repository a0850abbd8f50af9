#include "hoikit/metrics/point_errors.h"

#include <algorithm>
#include <cassert>

#include "hoikit/core/check.h"

namespace hoikit {

void PckOptions::Check() const {
  HOIKIT_CHECK_OPTION(PckOptions, steps, steps >= 2);
  HOIKIT_CHECK_OPTION(PckOptions, max_threshold, max_threshold > min_threshold);
  HOIKIT_CHECK_OPTION(PckOptions, min_threshold, min_threshold >= 0.0);
}

std::vector<double> PckThresholds(const PckOptions& options) {
  // numpy.linspace: start + i * step, the last one set to stop exactly.
  std::vector<double> t(options.steps);
  const double step =
      (options.max_threshold - options.min_threshold) / (options.steps - 1);
  for (int i = 0; i < options.steps; ++i) t[i] = i * step + options.min_threshold;
  t.back() = options.max_threshold;
  return t;
}

PointErrorAccumulator::PointErrorAccumulator(int num_points, const PckOptions& options)
    : num_points_(num_points),
      thresholds_(PckThresholds(options)),
      sums_(num_points, 0.0),
      counts_(static_cast<std::size_t>(num_points) * (options.steps + 1), 0) {}

void PointErrorAccumulator::Add(const Eigen::VectorXd& errors) {
  assert(errors.size() == num_points_);
  const std::size_t stride = thresholds_.size() + 1;
  for (int p = 0; p < num_points_; ++p) {
    const double e = errors[p];
    sums_[p] += e;
    // First threshold t with e <= t.
    const auto k =
        std::lower_bound(thresholds_.begin(), thresholds_.end(), e) - thresholds_.begin();
    ++counts_[p * stride + k];
  }
  ++num_frames_;
}

void PointErrorAccumulator::AddPoints(const Eigen::Matrix3Xd& gt,
                                      const Eigen::Matrix3Xd& pred) {
  Add((gt - pred).colwise().norm().transpose());
}

void PointErrorAccumulator::Merge(const PointErrorAccumulator& other) {
  assert(other.num_points_ == num_points_ && other.thresholds_ == thresholds_);
  for (int p = 0; p < num_points_; ++p) sums_[p] += other.sums_[p];
  for (std::size_t i = 0; i < counts_.size(); ++i) counts_[i] += other.counts_[i];
  num_frames_ += other.num_frames_;
}

PointErrorSummary PointErrorAccumulator::Summarise() const {
  PointErrorSummary s;
  s.num_frames = num_frames_;
  s.thresholds = thresholds_;
  const int steps = static_cast<int>(thresholds_.size());
  s.pck.assign(steps, 0.0);
  if (num_frames_ == 0 || num_points_ == 0) return s;
  const std::size_t stride = steps + 1;
  double norm = 0.0;  // np.trapz(ones, t)
  for (int k = 0; k + 1 < steps; ++k) norm += thresholds_[k + 1] - thresholds_[k];
  double mean_sum = 0.0, auc_sum = 0.0;
  std::vector<double> pck(steps);
  for (int p = 0; p < num_points_; ++p) {
    mean_sum += sums_[p] / num_frames_;
    std::int64_t cumulative = 0;
    for (int k = 0; k < steps; ++k) {
      cumulative += counts_[p * stride + k];
      pck[k] = static_cast<double>(cumulative) / num_frames_;
      s.pck[k] += pck[k];
    }
    double area = 0.0;
    for (int k = 0; k + 1 < steps; ++k) {
      area += (thresholds_[k + 1] - thresholds_[k]) * (pck[k + 1] + pck[k]) / 2.0;
    }
    auc_sum += area / norm;
  }
  s.mean = mean_sum / num_points_;
  s.auc = auc_sum / num_points_;
  for (double& v : s.pck) v /= num_points_;
  return s;
}

}  // namespace hoikit
