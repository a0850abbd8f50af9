// Starting poses for the keypoint refinement (keypoint_pose.h, step 2): EPnP
// (cv::solvePnP with SOLVEPNP_EPNP) on the keypoints' undistorted normalised rays,
// so every camera model is handled alike. EPnP is linear and has no notion of
// outliers, so besides the solve on all matches, each leave-one-out subset is solved
// when there are 6 or more matches (9 box keypoints: 10 solves of a few µs each);
// the caller keeps the start with the lowest robust cost.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/geometry/rigid3.h"

namespace hoikit {

// EPnP poses cam_from_object from `points_in_object` (metres) and the normalised
// image coordinates (X/Z, Y/Z) of their rays; one per subset solved, those with every
// point in front of the camera and finite values only.
std::vector<Rigid3d> EpnpStarts(const std::vector<Eigen::Vector3d>& points_in_object,
                                const std::vector<Eigen::Vector2d>& normalised);

}  // namespace hoikit
