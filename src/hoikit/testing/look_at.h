// The pose of a test camera looking at a point.
#pragma once

#include <Eigen/Core>

#include "hoikit/geometry/rigid3.h"

namespace hoikit::testing {

// cam_from_world of an OpenCV camera (x right, y down, z forward) at `eye` whose z axis
// points at `target`, its x axis along z x `up` (so `up` appears towards the image
// top). `up` must not be parallel to the viewing direction.
Rigid3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
               const Eigen::Vector3d& up);

}  // namespace hoikit::testing
