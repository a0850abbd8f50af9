#include "hoikit/metrics/pose_error.h"

#include <Eigen/LU>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <vector>

#include "hoikit/core/parallel.h"

namespace hoikit {

ObjectModelPoints::ObjectModelPoints(const Eigen::Matrix3Xd& points_in_model)
    : points_(points_in_model),
      index_(points_in_model),
      neighbors_(points_in_model.cols()),
      neighbor_radius_(points_in_model.cols(), std::numeric_limits<double>::infinity()) {
  constexpr int kNeighbors = 8;
  ParallelFor(0, neighbors_.size(), [&](std::size_t i) {
    neighbors_[i] = index_.NeighborsOf(static_cast<int>(i), kNeighbors);
    if (static_cast<Eigen::Index>(neighbors_[i].size()) < points_.cols() - 1) {
      neighbor_radius_[i] = (points_.col(neighbors_[i].back()) - points_.col(i)).norm();
    }
  });
  const int n = static_cast<int>(points_.cols());
  parent_.assign(n, -1);
  std::vector<bool> seen(n, false);
  for (int root = 0; root < n; ++root) {
    if (seen[root]) continue;
    seen[root] = true;
    std::size_t head = order_.size();
    order_.push_back(root);
    while (head < order_.size()) {
      const int at = order_[head++];
      for (const int nb : neighbors_[at]) {
        if (seen[nb]) continue;
        seen[nb] = true;
        parent_[nb] = at;
        order_.push_back(nb);
      }
    }
  }
}

namespace {

// The model points under `pose`: R x + t per column.
Eigen::Matrix3Xd Posed(const ObjectPose& pose, const Eigen::Matrix3Xd& points_in_model) {
  return (pose.rotation * points_in_model).colwise() + pose.translation;
}

}  // namespace

double AddError(const ObjectPose& est, const ObjectPose& gt,
                const Eigen::Matrix3Xd& points_in_model) {
  if (points_in_model.cols() == 0) return 0.0;
  return (Posed(est, points_in_model) - Posed(gt, points_in_model))
      .colwise()
      .norm()
      .mean();
}

double AddSError(const ObjectPose& est, const ObjectPose& gt,
                 const ObjectModelPoints& model) {
  const Eigen::Matrix3Xd& x = model.points();
  if (x.cols() == 0) return 0.0;
  // Map the ground-truth-posed points into the estimate's model frame.
  const Eigen::Matrix3d r = est.rotation.transpose() * gt.rotation;
  const Eigen::Vector3d t = est.rotation.transpose() * (gt.translation - est.translation);
  double sum = 0.0;
  std::vector<int> ended(x.cols(), -1);  // where each query's walk ended
  for (const int j : model.order()) {
    const Eigen::Vector3d q = r * x.col(j) + t;
    // Walk downhill on the neighbour graph from the same-index point, or from where
    // the adjacent (parent) query ended if that is closer; the best point found bounds
    // the nearest one and prunes the exact search.
    int at = j;
    double best = (q - x.col(j)).squaredNorm();
    if (const int p = model.parent(j); p >= 0) {
      const double d2 = (q - x.col(ended[p])).squaredNorm();
      if (d2 < best) {
        best = d2;
        at = ended[p];
      }
    }
    for (bool moved = true; moved;) {
      moved = false;
      for (const int n : model.neighbors(at)) {
        const double d2 = (q - x.col(n)).squaredNorm();
        if (d2 < best) {
          best = d2;
          at = n;
          moved = true;
        }
      }
    }
    ended[j] = at;
    const double hint = std::sqrt(best);
    if (2.0 * hint < model.neighbor_radius(at) * (1.0 - 1e-12)) {
      sum += hint;
      continue;
    }
    const double d = model.index().NearestDistanceBelow(q, hint);
    sum += std::min(d, hint);
  }
  return sum / static_cast<double>(x.cols());
}

double AddSBruteForce(const ObjectPose& est, const ObjectPose& gt,
                      const Eigen::Matrix3Xd& points_in_model) {
  if (points_in_model.cols() == 0) return 0.0;
  return BruteForceNearestDistances(Posed(gt, points_in_model), Posed(est, points_in_model))
      .mean();
}

double RotationErrorRad(const Eigen::Matrix3d& r_est, const Eigen::Matrix3d& r_gt) {
  double c = 0.5 * ((r_est * r_gt.inverse()).trace() - 1.0);
  c = std::clamp(c, -1.0, 1.0);
  return std::acos(c);
}

double TranslationError(const Eigen::Vector3d& t_est, const Eigen::Vector3d& t_gt) {
  return (t_gt - t_est).norm();
}

bool AddCorrect(double error, double diameter, double fraction) {
  return error < fraction * diameter;
}

double ModelDiameter(const Eigen::Matrix3Xd& points) {
  const Eigen::Index n = points.cols();
  if (n < 2) return 0.0;
  const std::size_t chunks = std::min<std::size_t>(static_cast<std::size_t>(n), 256);
  std::vector<double> best(chunks, 0.0);
  ParallelFor(0, chunks, [&](std::size_t c) {
    double b = 0.0;
    for (Eigen::Index i = static_cast<Eigen::Index>(c); i < n;
         i += static_cast<Eigen::Index>(chunks)) {
      for (Eigen::Index j = i + 1; j < n; ++j) {
        b = std::max(b, (points.col(i) - points.col(j)).squaredNorm());
      }
    }
    best[c] = b;
  });
  return std::sqrt(*std::max_element(best.begin(), best.end()));
}

}  // namespace hoikit
