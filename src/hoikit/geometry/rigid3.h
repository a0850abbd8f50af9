// Rigid3d: a rigid transform target_from_source, x_in_target = R * x_in_source + t.
// Name variables for the frames they map between (cam_from_box, box_from_object), so
// that compositions read left to right: cam_from_object = cam_from_box * box_from_object.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hoikit {

struct Rigid3d {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  // unit quaternion
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();         // metres

  Rigid3d() = default;
  Rigid3d(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation)
      : rotation(rotation.normalized()), translation(translation) {}
  Rigid3d(const Eigen::Matrix3d& rotation_matrix, const Eigen::Vector3d& translation)
      : rotation(Eigen::Quaterniond(rotation_matrix).normalized()),
        translation(translation) {}

  // The homogeneous 4x4 matrix [R t; 0 1].
  Eigen::Matrix4d ToMatrix4() const;
  // From a 4x4 (or 3x4) matrix whose upper-left block is a rotation. The rotation is
  // re-orthonormalised (nearest rotation), so small numeric drift in files is harmless.
  static Rigid3d FromMatrix(const Eigen::Matrix<double, 3, 4>& matrix);
  static Rigid3d FromMatrix(const Eigen::Matrix4d& matrix);

  Rigid3d Inverse() const;

  Eigen::Matrix3d RotationMatrix() const { return rotation.toRotationMatrix(); }
};

// (a_from_b * b_from_c) = a_from_c.
Rigid3d operator*(const Rigid3d& a_from_b, const Rigid3d& b_from_c);
// x_in_target = target_from_source * x_in_source.
Eigen::Vector3d operator*(const Rigid3d& target_from_source,
                          const Eigen::Vector3d& x_in_source);

// Interpolates between two poses: rotation by slerp, translation linearly.
// t = 0 gives a, t = 1 gives b.
Rigid3d Interpolate(const Rigid3d& a, const Rigid3d& b, double t);

// Angle of the relative rotation between a and b, radians in [0, pi].
double RotationDistance(const Rigid3d& a, const Rigid3d& b);
// Distance between the translations, metres.
double TranslationDistance(const Rigid3d& a, const Rigid3d& b);

}  // namespace hoikit
