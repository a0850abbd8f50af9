// What the statics of a grasp at rest are computed from (seed 004 §4.3): per rotation
// step, gravity in the object frame (from the tracked box_from_object) and, per
// fingertip, the contact point and inward normal (from the tracked object_from_finger)
// with the sensor's normal-force reading.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hoikit {

struct ContactReading {
  std::string finger;
  Eigen::Vector3d point_in_object = Eigen::Vector3d::Zero();    // metres
  Eigen::Vector3d normal_in_object = Eigen::Vector3d::UnitZ();  // unit, into the object
  double normal_n = 0.0;  // the sensor's reading of the normal force, newtons
};

struct GraspStep {
  int step = 0;
  // Gravitational acceleration in the object frame, m/s^2 (magnitude g): the box
  // frame's -z rotated by the step's object_from_box.
  Eigen::Vector3d gravity_in_object = Eigen::Vector3d::Zero();
  std::vector<ContactReading> contacts;
};

// Two unit vectors spanning the plane normal to `n` (unit), right-handed with it (v
// may be null).
void TangentBasis(const Eigen::Vector3d& n, Eigen::Vector3d* u, Eigen::Vector3d* v);

}  // namespace hoikit
