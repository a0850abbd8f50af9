// The second minimum of a keypoint pose (keypoint_pose.h, step 6). Points close to a
// plane, seen at weak perspective, project almost alike when the plane is tilted by
// +α or −α about the line of sight (the two-fold ambiguity of planar PnP that IPPE
// returns both halves of): the second minimum lies near the pose whose plane normal
// is mirrored through the line of sight to the points' centroid. MirroredStart gives
// that pose; the caller refines it and compares the costs.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "hoikit/geometry/rigid3.h"

namespace hoikit {

// Thinnest over widest extent of the points (ratio of the smallest to the largest
// singular value of the centred 3×n matrix); 0 for fewer than 3 points.
double ThinnestToWidest(const std::vector<Eigen::Vector3d>& points);

// The pose with the points' best-fit plane normal mirrored through the line of sight,
// turning about the centroid (which stays where `cam_from_object` puts it). nullopt
// when the mirrored normal is within `min_angle_rad` of the original (the plane faces
// the camera: both halves coincide).
std::optional<Rigid3d> MirroredStart(const std::vector<Eigen::Vector3d>& points_in_object,
                                     const Rigid3d& cam_from_object, double min_angle_rad);

}  // namespace hoikit
