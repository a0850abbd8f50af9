// F-score between a predicted and a ground-truth point set, as FreiHAND's and HO-3D's
// calculate_fscore: nearest-neighbour distances in both directions; a point matches
// when its distance is strictly below the threshold; precision is the fraction of
// ground-truth points matched, recall the fraction of predicted points matched (the
// reference's naming), F = 2PR / (P + R), and 0 when P + R = 0 or a set is empty.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "hoikit/metrics/nearest_neighbor.h"

namespace hoikit {

struct FScore {
  double threshold = 0.0;  // metres
  double fscore = 0.0;
  double precision = 0.0;
  double recall = 0.0;
};

// One FScore per threshold; the indices must be built over `gt` and `pred`.
std::vector<FScore> FScores(const Eigen::Matrix3Xd& gt, const PointIndex& gt_index,
                            const Eigen::Matrix3Xd& pred, const PointIndex& pred_index,
                            std::span<const double> thresholds);

// Convenience: builds both indices.
std::vector<FScore> FScores(const Eigen::Matrix3Xd& gt, const Eigen::Matrix3Xd& pred,
                            std::span<const double> thresholds);

}  // namespace hoikit
