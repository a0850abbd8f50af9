#include "hoikit/geometry/look_at.h"

#include <cassert>

namespace hoikit {

Eigen::Matrix3d WorldFromCamRotationLookingAt(const Eigen::Vector3d& eye_in_world,
                                              const Eigen::Vector3d& target_in_world,
                                              const Eigen::Vector3d& up_in_world) {
  assert((target_in_world - eye_in_world).norm() > 0.0);
  const Eigen::Vector3d z = (target_in_world - eye_in_world).normalized();
  Eigen::Vector3d x = z.cross(up_in_world);
  if (x.norm() < 1e-9) x = z.unitOrthogonal();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d world_from_cam;
  world_from_cam << x, y, z;
  return world_from_cam;
}

Rigid3d CamFromWorldLookingAt(const Eigen::Vector3d& eye_in_world,
                              const Eigen::Vector3d& target_in_world,
                              const Eigen::Vector3d& up_in_world) {
  const Eigen::Matrix3d cam_from_world =
      WorldFromCamRotationLookingAt(eye_in_world, target_in_world, up_in_world)
          .transpose();
  return Rigid3d(cam_from_world, -cam_from_world * eye_in_world);
}

}  // namespace hoikit
