// Rotation helpers templated on the scalar type, for Ceres cost functors (T = double or
// ceres::Jet). They wrap ceres/rotation.h (whose angle-axis code has exact derivatives
// at angle_axis = 0) in Eigen types; the conventions are those of rotation.h: active
// rotations, angle-axis = axis * angle in radians.
//
// Kept apart from rotation.h because ceres/rotation.h pulls in glog's macros.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "ceres/rotation.h"

namespace hoikit {

// Rodrigues' formula, R(angle_axis).
template <typename T>
Eigen::Matrix<T, 3, 3> RotationFromAngleAxis(const Eigen::Matrix<T, 3, 1>& angle_axis) {
  Eigen::Matrix<T, 3, 3> rotation;
  ceres::AngleAxisToRotationMatrix(angle_axis.data(),
                                   ceres::ColumnMajorAdapter3x3(rotation.data()));
  return rotation;
}

// R(angle_axis) * point without forming the matrix.
template <typename T>
Eigen::Matrix<T, 3, 1> AngleAxisRotatePoint(const Eigen::Matrix<T, 3, 1>& angle_axis,
                                            const Eigen::Matrix<T, 3, 1>& point) {
  Eigen::Matrix<T, 3, 1> result;
  ceres::AngleAxisRotatePoint(angle_axis.data(), point.data(), result.data());
  return result;
}

// The active rotation of seed 000 Eq. 7, R = Rz(yaw) Ry(pitch) Rx(roll), for autodiff
// over Euler angles (radians). Equal to RotationFromEuler() of rotation.h for doubles.
template <typename T>
Eigen::Matrix<T, 3, 3> RotationFromEulerZYX(const T& yaw, const T& pitch, const T& roll) {
  using std::cos;
  using std::sin;
  const T cy = cos(yaw), sy = sin(yaw);
  const T cp = cos(pitch), sp = sin(pitch);
  const T cr = cos(roll), sr = sin(roll);
  Eigen::Matrix<T, 3, 3> r;
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return r;
}

}  // namespace hoikit
