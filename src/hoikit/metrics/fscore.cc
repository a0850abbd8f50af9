#include "hoikit/metrics/fscore.h"

#include <algorithm>
#include <cmath>

namespace hoikit {
namespace {

double Distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double dx = a.x() - b.x(), dy = a.y() - b.y(), dz = a.z() - b.z();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// Number of points of `queries` strictly within each threshold of the set `points`
// (indexed by `index`). With `corresponding` (same sizes, as MANO meshes), the
// distance h to the same-index point bounds the nearest one: every threshold above h
// is matched without a search, and only the thresholds at or below h are searched.
std::vector<int> CountMatched(const Eigen::Matrix3Xd& queries,
                              const Eigen::Matrix3Xd& points, const PointIndex& index,
                              std::span<const double> sorted, bool corresponding) {
  const std::size_t nt = sorted.size();
  std::vector<int> counts(nt, 0);
  for (Eigen::Index i = 0; i < queries.cols(); ++i) {
    const Eigen::Vector3d q = queries.col(i);
    // Thresholds [known, nt) are matched through the hint.
    std::size_t known = nt;
    if (corresponding) {
      const double h = Distance(q, points.col(i));
      known = std::upper_bound(sorted.begin(), sorted.end(), h) - sorted.begin();
      // sorted[known - 1] <= h < sorted[known]
    }
    for (std::size_t k = known; k < nt; ++k) ++counts[k];
    if (known == 0) continue;
    if (known == 1) {
      if (index.AnyWithin(q, sorted[0])) ++counts[0];
      continue;
    }
    const double d = index.NearestDistanceBelow(q, sorted[known - 1]);
    for (std::size_t k = 0; k < known; ++k) {
      if (d < sorted[k]) ++counts[k];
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
  std::vector<double> sorted(thresholds.begin(), thresholds.end());
  std::sort(sorted.begin(), sorted.end());
  const bool corresponding = gt.cols() == pred.cols();
  const std::vector<int> gt_matched =
      CountMatched(gt, pred, pred_index, sorted, corresponding);
  const std::vector<int> pred_matched =
      CountMatched(pred, gt, gt_index, sorted, corresponding);
  for (std::size_t k = 0; k < thresholds.size(); ++k) {
    FScore& f = out[k];
    const std::size_t rank =
        std::lower_bound(sorted.begin(), sorted.end(), thresholds[k]) - sorted.begin();
    f.recall = static_cast<double>(pred_matched[rank]) / static_cast<double>(pred.cols());
    f.precision = static_cast<double>(gt_matched[rank]) / static_cast<double>(gt.cols());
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

}  // namespace hoikit
