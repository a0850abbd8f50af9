// Rotations: conversions between rotation matrices, quaternions, angle-axis vectors and
// Euler angles with the convention in the type's name (DESIGN.md "Rotations").
//
// All rotations are active: R maps a vector's coordinates in the rotated (source) frame
// to the fixed (target) frame, x_in_target = R * x_in_source, as Rigid3d does. Angles are
// radians. Angle-axis vectors are axis * angle with angle = norm in [0, pi].
//
// Euler conventions, seed 000 §3.2. With Rx, Ry, Rz the elementary active rotations
// about x, y, z (the matrices printed in seed 000 Eq. 7):
//   EulerIntrinsicZYX (yaw-pitch-roll, seed 000 convention (1), Eq. 7): rotate about z by
//     yaw, then about the new y by pitch, then about the newest x by roll:
//       R = Rz(yaw) * Ry(pitch) * Rx(roll)                            (seed 000 Eq. 7)
//   EulerExtrinsicXYZ (roll-pitch-yaw, seed 000 convention (2)): rotate about the fixed x
//     by roll, then about the fixed y by pitch, then about the fixed z by yaw:
//       R = Rz(yaw) * Ry(pitch) * Rx(roll)
//   Hence the equivalence seed 000 states after Eq. 8: extrinsic x-y-z rotations by
//   (alpha, beta, gamma) equal intrinsic z-y-x rotations by (gamma, beta, alpha), i.e.
//   the same angle about each axis; ToExtrinsicXYZ / ToIntrinsicZYX move the angles
//   between the two structs and the matrix does not change.
//
// Two places where the printed equations of seed 000 must not be followed literally:
//   * The expanded product in Eq. 7 drops terms (e.g. r12 there is cos(g) sin(b) sin(a);
//     the product Rz(g) Ry(b) Rx(a) gives cos(g) sin(b) sin(a) - sin(g) cos(a)). hoikit
//     uses the product, not the printed expansion.
//   * Eq. 8 writes R_xyz^out = Rx(alpha) Ry(beta) Rz(gamma) and calls it the transpose of
//     Eq. 7. That product is the *intrinsic* x-y-z (equivalently extrinsic z-y-x)
//     rotation, and it is the transpose of Eq. 7 only with all angles negated:
//     (Rz(g) Ry(b) Rx(a))^T = Rx(-a) Ry(-b) Rz(-g). Extrinsic x-y-z rotations compose
//     by left-multiplication, Rz(g) Ry(b) Rx(a), which is the paper's stated
//     equivalence. rotation_test.cc checks all three statements.
//
// Axis names: hoikit names the angle about x "roll", about y "pitch", about z "yaw" (the
// field names above). Seed 000's ranging model (Eq. 9-14) calls the camera's angle about
// its x axis "pitch" (alpha) and about its y axis "yaw" (beta), because in the camera
// frame x points right and y down; callers implementing Eq. 11 use the angle about x.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hoikit {

struct EulerIntrinsicZYX {
  double yaw = 0;    // radians, about z, applied first
  double pitch = 0;  // radians, about the new y
  double roll = 0;   // radians, about the newest x, applied last
};

struct EulerExtrinsicXYZ {
  double roll = 0;   // radians, about the fixed x, applied first
  double pitch = 0;  // radians, about the fixed y
  double yaw = 0;    // radians, about the fixed z, applied last
};

// R = Rz(yaw) Ry(pitch) Rx(roll) (seed 000 Eq. 7, as a product).
Eigen::Matrix3d RotationFromEuler(const EulerIntrinsicZYX& euler);
// R = Rz(yaw) Ry(pitch) Rx(roll): extrinsic rotations compose by left-multiplication.
Eigen::Matrix3d RotationFromEuler(const EulerExtrinsicXYZ& euler);

// Inverse of RotationFromEuler. Ranges: pitch in [-pi/2, pi/2], yaw and roll in
// (-pi, pi]. Gimbal lock (|cos(pitch)| below kGimbalLockCosPitch, i.e. pitch = +-pi/2 to
// within double rounding): yaw and roll then rotate about the same axis and only their
// difference (pitch = +pi/2) or sum (pitch = -pi/2) is defined; hoikit returns roll = 0
// and puts the whole angle into yaw. Close to, but not at, the lock the individual
// angles are ill-conditioned, but RotationFromEuler(result) reproduces `rotation` to
// double precision everywhere. `rotation` must be a rotation matrix (orthonormal,
// det +1); small drift (1e-9) is harmless.
EulerIntrinsicZYX EulerIntrinsicZYXFromRotation(const Eigen::Matrix3d& rotation);
EulerExtrinsicXYZ EulerExtrinsicXYZFromRotation(const Eigen::Matrix3d& rotation);

// The equivalence of seed 000 (text after Eq. 8): the same angle about each axis.
EulerExtrinsicXYZ ToExtrinsicXYZ(const EulerIntrinsicZYX& euler);
EulerIntrinsicZYX ToIntrinsicZYX(const EulerExtrinsicXYZ& euler);

// Below this |cos(pitch)| the Euler decomposition treats the rotation as gimbal-locked.
// cos(pi/2) in double is 6e-17 and a product of three rotation matrices carries errors
// of a few 1e-16, so 1e-14 separates "exactly +-90 degrees" from any pitch that differs
// from it by more than 1e-14 rad.
inline constexpr double kGimbalLockCosPitch = 1e-14;

// Angle-axis vector (axis * angle, angle in [0, pi]) of a rotation matrix, accurate for
// tiny angles and for angles near pi. At angle = pi the sign of the axis is arbitrary.
Eigen::Vector3d AngleAxisFromRotation(const Eigen::Matrix3d& rotation);
// Rodrigues' formula; accurate for tiny angles (|angle_axis| down to 0).
Eigen::Matrix3d RotationFromAngleAxis(const Eigen::Vector3d& angle_axis);

// Quaternion forms (unit quaternions; q and -q are the same rotation).
Eigen::Quaterniond QuaternionFromRotation(const Eigen::Matrix3d& rotation);
Eigen::Matrix3d RotationFromQuaternion(const Eigen::Quaterniond& quaternion);
Eigen::Vector3d AngleAxisFromQuaternion(const Eigen::Quaterniond& quaternion);
Eigen::Quaterniond QuaternionFromAngleAxis(const Eigen::Vector3d& angle_axis);

// Angle of a rotation, radians in [0, pi]; accurate for tiny angles.
double RotationAngle(const Eigen::Matrix3d& rotation);

// Templated (ceres::Jet) forms for cost functors: rotation_autodiff.h.

}  // namespace hoikit
