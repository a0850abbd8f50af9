#include "hoikit/metrics/fscore.h"

#include <algorithm>

namespace hoikit::metrics {
namespace {

// Number of points of `queries` within each threshold (strictly) of `index`.
std::vector<int> CountMatched(const Eigen::Matrix3Xd& queries, const PointIndex& index,
                              std::span<const double> thresholds) {
  std::vector<int> counts(thresholds.size(), 0);
  const double max_threshold = *std::max_element(thresholds.begin(), thresholds.end());
  for (Eigen::Index i = 0; i < queries.cols(); ++i) {
    const double d = index.NearestDistanceBelow(queries.col(i), max_threshold);
    for (std::size_t k = 0; k < thresholds.size(); ++k) {
      if (d < thresholds[k]) ++counts[k];
    }
  }
  return counts;
}

}  // namespace

std::vector<FScore> FScores(const Eigen::Matrix3Xd& gt, const PointIndex& gt_index,
                            const Eigen::Matrix3Xd& pred, const PointIndex& pred_index,
                            std::span<const double> thresholds) {
  std::vector<FScore> out(thresholds.size());
  for (std::size_t k = 0; k < thresholds.size(); ++k) out[k].threshold = thresholds[k];
  if (gt.cols() == 0 || pred.cols() == 0 || thresholds.empty()) return out;
  const std::vector<int> gt_matched = CountMatched(gt, pred_index, thresholds);
  const std::vector<int> pred_matched = CountMatched(pred, gt_index, thresholds);
  for (std::size_t k = 0; k < thresholds.size(); ++k) {
    FScore& f = out[k];
    f.recall = static_cast<double>(pred_matched[k]) / static_cast<double>(pred.cols());
    f.precision = static_cast<double>(gt_matched[k]) / static_cast<double>(gt.cols());
    f.fscore = f.recall + f.precision > 0.0
                   ? 2.0 * f.recall * f.precision / (f.recall + f.precision)
                   : 0.0;
  }
  return out;
}

std::vector<FScore> FScores(const Eigen::Matrix3Xd& gt, const Eigen::Matrix3Xd& pred,
                            std::span<const double> thresholds) {
  const PointIndex gt_index(gt), pred_index(pred);
  return FScores(gt, gt_index, pred, pred_index, thresholds);
}

}  // namespace hoikit::metrics
