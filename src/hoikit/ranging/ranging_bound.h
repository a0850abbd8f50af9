// The physical limit of monocular palm ranging: the Cramér-Rao bound on the distance
// of the palm centre given Gaussian keypoint noise, for an estimator that knows the
// palm's rigid 3D structure exactly (the best any method using these keypoints can do
// without a temporal prior). Used by `hoikit range eval` as the "limit" row.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace hoikit {

// Standard deviation (metres) of an efficient unbiased estimate of |centre| from the
// projections of `points_in_cam` (the usable palm keypoints, metres, camera frame)
// with isotropic pixel noise `sigma_px` on each coordinate, for a pinhole camera with
// focal lengths `focal_xy`. The pose has 6 degrees of freedom (rotation about `centre`
// and translation); nullopt with fewer than 3 points or a singular Fisher matrix.
std::optional<double> DistanceCrbStd(const std::vector<Eigen::Vector3d>& points_in_cam,
                                     const Eigen::Vector3d& centre_in_cam,
                                     double sigma_px, const Eigen::Vector2d& focal_xy);

// Expected relative absolute error E|d̂ - d| / d of a Gaussian estimate with that
// standard deviation: sqrt(2 / π) σ / d. This is what an MRE (seed 000 Eq. 25) of an
// efficient unbiased estimator converges to.
double ExpectedRelativeError(double std_dev, double distance);

}  // namespace hoikit
