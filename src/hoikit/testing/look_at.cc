#include "hoikit/testing/look_at.h"

namespace hoikit::testing {

Rigid3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
               const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(up).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d cam_from_world;
  cam_from_world.row(0) = x;
  cam_from_world.row(1) = y;
  cam_from_world.row(2) = z;
  return Rigid3d(cam_from_world, -cam_from_world * eye);
}

}  // namespace hoikit::testing
