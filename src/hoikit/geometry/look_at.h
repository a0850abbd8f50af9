// A camera placed by where it is and what it looks at, in the camera convention of
// every hoikit rig (OpenCV's: x right, y down, z forward along the optical axis).
//
//   cam_from_world = CamFromWorldLookingAt(eye_in_world, target_in_world, up_in_world)
//
// z points from `eye` to `target`; x = z × up (normalised) is the image's right; y =
// z × x is the image's down, so `up` appears upwards in the image (the camera has no
// roll about its optical axis with respect to `up`). `up` need not be orthogonal to
// the line of sight; when it is parallel to it, x is any unit vector orthogonal to z.
// The camera centre is `eye`: cam_from_world * eye = 0.
#pragma once

#include <Eigen/Core>

#include "hoikit/geometry/rigid3.h"

namespace hoikit {

// Asserts eye != target.
Rigid3d CamFromWorldLookingAt(const Eigen::Vector3d& eye_in_world,
                              const Eigen::Vector3d& target_in_world,
                              const Eigen::Vector3d& up_in_world);

// The rotation part of the inverse, world_from_cam: its columns are the camera's x, y
// and z axes in the world. Also places anything else that "faces" a direction with an
// upright hint, e.g. a board whose z axis points from `eye` to `target`.
Eigen::Matrix3d WorldFromCamRotationLookingAt(const Eigen::Vector3d& eye_in_world,
                                              const Eigen::Vector3d& target_in_world,
                                              const Eigen::Vector3d& up_in_world);

}  // namespace hoikit
