#include "hoikit/metrics/pose_error.h"

#include <Eigen/LU>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <vector>

#include "hoikit/core/parallel.h"

namespace hoikit::metrics {

ObjectModelPoints::ObjectModelPoints(const Eigen::Matrix3Xd& points_in_model)
    : points_(points_in_model), index_(points_in_model) {}

double AddError(const ObjectPose& est, const ObjectPose& gt,
                const Eigen::Matrix3Xd& points_in_model) {
  if (points_in_model.cols() == 0) return 0.0;
  const Eigen::Matrix3Xd p_est =
      (est.rotation * points_in_model).colwise() + est.translation;
  const Eigen::Matrix3Xd p_gt =
      (gt.rotation * points_in_model).colwise() + gt.translation;
  return (p_est - p_gt).colwise().norm().mean();
}

double AddSError(const ObjectPose& est, const ObjectPose& gt,
                 const ObjectModelPoints& model) {
  const Eigen::Matrix3Xd& x = model.points();
  if (x.cols() == 0) return 0.0;
  // Map the ground-truth-posed points into the estimate's model frame.
  const Eigen::Matrix3d r = est.rotation.transpose() * gt.rotation;
  const Eigen::Vector3d t = est.rotation.transpose() * (gt.translation - est.translation);
  double sum = 0.0;
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    const Eigen::Vector3d q = r * x.col(j) + t;
    // The same-index point bounds the nearest one, which prunes the search at once.
    const double hint = (q - x.col(j)).norm();
    const double d = model.index().NearestDistanceBelow(q, hint);
    sum += std::min(d, hint);
  }
  return sum / static_cast<double>(x.cols());
}

double AddSBruteForce(const ObjectPose& est, const ObjectPose& gt,
                      const Eigen::Matrix3Xd& points_in_model) {
  if (points_in_model.cols() == 0) return 0.0;
  const Eigen::Matrix3Xd p_est =
      (est.rotation * points_in_model).colwise() + est.translation;
  const Eigen::Matrix3Xd p_gt =
      (gt.rotation * points_in_model).colwise() + gt.translation;
  return BruteForceNearestDistances(p_gt, p_est).mean();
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

}  // namespace hoikit::metrics
