#include "hoikit/device/device_grasp.h"

#include <cmath>
#include <numbers>

namespace hoikit {

int NearestWorldStep(const BoxWorld& world, double angle_rad) {
  const int steps = static_cast<int>(world.rotation_rad.size());
  const double turns = angle_rad / (2 * std::numbers::pi);
  const long nearest = std::lround((turns - std::floor(turns)) * steps);
  return static_cast<int>(nearest % steps);
}

GraspForces GraspForcesAtAngle(const BoxWorld& world, double angle_rad,
                               const GraspForceOptions& options, Rng* rng) {
  const Eigen::Matrix3d box_from_hand =
      Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d box_from_object =
      box_from_hand * world.hand_from_object.RotationMatrix();
  const Eigen::Vector3d gravity_in_object =
      box_from_object.transpose() * Eigen::Vector3d(0, 0, -1);
  return SolveGraspForces(world.contacts[NearestWorldStep(world, angle_rad)],
                          world.object.mass, gravity_in_object, options, rng);
}

}  // namespace hoikit
