// A Rigid3d laid out as Ceres parameter blocks: quaternion (Eigen order x, y, z, w,
// for ceres::EigenQuaternionManifold) and translation (metres).
#pragma once

#include <Eigen/Geometry>

#include "hoikit/geometry/rigid3.h"

namespace hoikit {

struct PoseBlock {
  double q[4] = {0.0, 0.0, 0.0, 1.0};
  double t[3] = {0.0, 0.0, 0.0};

  PoseBlock() = default;
  explicit PoseBlock(const Rigid3d& pose) {
    const Eigen::Quaterniond r = pose.rotation.normalized();
    q[0] = r.x();
    q[1] = r.y();
    q[2] = r.z();
    q[3] = r.w();
    for (int i = 0; i < 3; ++i) t[i] = pose.translation[i];
  }

  Rigid3d ToRigid3d() const {
    return Rigid3d(Eigen::Quaterniond(q[3], q[0], q[1], q[2]),
                   Eigen::Vector3d(t[0], t[1], t[2]));
  }
};

}  // namespace hoikit
