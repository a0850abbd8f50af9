#include "hoikit/geometry/rotation.h"

#include <cmath>
#include <numbers>

namespace hoikit {
namespace {

// Elementary active rotations (the three matrices of seed 000 Eq. 7).
Eigen::Matrix3d Rx(double a) {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return r;
}
Eigen::Matrix3d Ry(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return r;
}
Eigen::Matrix3d Rz(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return r;
}

// atan2 in (-pi, pi]: atan2 gives -pi for (-0.0, x < 0), the same angle as +pi.
double Atan2HalfOpen(double y, double x) {
  const double a = std::atan2(y, x);
  return a == -std::numbers::pi ? std::numbers::pi : a;
}

}  // namespace

Eigen::Matrix3d RotationFromEuler(const EulerIntrinsicZYX& euler) {
  // Intrinsic z, y', x'': each rotation about a moving axis right-multiplies.
  return Rz(euler.yaw) * Ry(euler.pitch) * Rx(euler.roll);
}

Eigen::Matrix3d RotationFromEuler(const EulerExtrinsicXYZ& euler) {
  // Extrinsic x, y, z: each rotation about a fixed axis left-multiplies.
  return Rz(euler.yaw) * Ry(euler.pitch) * Rx(euler.roll);
}

EulerIntrinsicZYX EulerIntrinsicZYXFromRotation(const Eigen::Matrix3d& r) {
  // R = Rz(y) Ry(p) Rx(r) has third row (-sin p, cos p sin r, cos p cos r) and first
  // column cos p (cos y, sin y, 0)^T.
  EulerIntrinsicZYX e;
  const double cos_pitch = std::hypot(r(2, 1), r(2, 2));
  e.pitch = std::atan2(-r(2, 0), cos_pitch);  // in [-pi/2, pi/2] since cos_pitch >= 0
  e.roll = cos_pitch < kGimbalLockCosPitch ? 0.0 : Atan2HalfOpen(r(2, 1), r(2, 2));
  // Yaw from R Rx(roll)^T = Rz(y) Ry(p), whose second column is (-sin y, cos y, 0)^T:
  // well conditioned for every pitch, so yaw absorbs whatever roll cannot resolve near
  // the lock and the matrix round trip stays exact.
  const double cr = std::cos(e.roll), sr = std::sin(e.roll);
  const double m01 = r(0, 1) * cr - r(0, 2) * sr;
  const double m11 = r(1, 1) * cr - r(1, 2) * sr;
  e.yaw = Atan2HalfOpen(-m01, m11);
  return e;
}

EulerExtrinsicXYZ EulerExtrinsicXYZFromRotation(const Eigen::Matrix3d& rotation) {
  return ToExtrinsicXYZ(EulerIntrinsicZYXFromRotation(rotation));
}

EulerExtrinsicXYZ ToExtrinsicXYZ(const EulerIntrinsicZYX& euler) {
  return {.roll = euler.roll, .pitch = euler.pitch, .yaw = euler.yaw};
}

EulerIntrinsicZYX ToIntrinsicZYX(const EulerExtrinsicXYZ& euler) {
  return {.yaw = euler.yaw, .pitch = euler.pitch, .roll = euler.roll};
}

Eigen::Vector3d AngleAxisFromQuaternion(const Eigen::Quaterniond& quaternion) {
  Eigen::Quaterniond q = quaternion.normalized();
  if (q.w() < 0) {
    q.coeffs() = -q.coeffs();  // angle in [0, pi]
  }
  const double sin_half = q.vec().norm();
  if (sin_half == 0.0) {
    return Eigen::Vector3d::Zero();
  }
  // atan2 stays accurate at both ends, unlike acos(w) near 0 or asin(|v|) near pi.
  const double angle = 2.0 * std::atan2(sin_half, q.w());
  return q.vec() * (angle / sin_half);
}

Eigen::Quaterniond QuaternionFromAngleAxis(const Eigen::Vector3d& angle_axis) {
  const double angle = angle_axis.norm();
  if (angle == 0.0) {
    return Eigen::Quaterniond::Identity();
  }
  const double half = 0.5 * angle;
  const Eigen::Vector3d v = angle_axis * (std::sin(half) / angle);
  return Eigen::Quaterniond(std::cos(half), v.x(), v.y(), v.z());
}

Eigen::Quaterniond QuaternionFromRotation(const Eigen::Matrix3d& rotation) {
  // Eigen picks the largest of w, x, y, z to divide by (Shepperd's method).
  return Eigen::Quaterniond(rotation).normalized();
}

Eigen::Matrix3d RotationFromQuaternion(const Eigen::Quaterniond& quaternion) {
  return quaternion.normalized().toRotationMatrix();
}

Eigen::Vector3d AngleAxisFromRotation(const Eigen::Matrix3d& rotation) {
  return AngleAxisFromQuaternion(QuaternionFromRotation(rotation));
}

Eigen::Matrix3d RotationFromAngleAxis(const Eigen::Vector3d& angle_axis) {
  const double theta2 = angle_axis.squaredNorm();
  Eigen::Matrix3d k;  // [w]x
  k << 0, -angle_axis.z(), angle_axis.y(), angle_axis.z(), 0, -angle_axis.x(),
      -angle_axis.y(), angle_axis.x(), 0;
  // R = I + a [w]x + b [w]x^2 with a = sin(t)/t, b = (1 - cos t)/t^2. Below t ~ 1e-4 the
  // Taylor series to t^4 is exact in double and avoids the cancellation in 1 - cos t.
  double a, b;
  if (theta2 < 1e-8) {
    a = 1.0 - theta2 / 6.0 + theta2 * theta2 / 120.0;
    b = 0.5 - theta2 / 24.0 + theta2 * theta2 / 720.0;
  } else {
    const double theta = std::sqrt(theta2);
    a = std::sin(theta) / theta;
    const double s = std::sin(0.5 * theta) / theta;
    b = 2.0 * s * s;  // (1 - cos t)/t^2 = 2 sin^2(t/2)/t^2, no cancellation
  }
  return Eigen::Matrix3d::Identity() + a * k + b * k * k;
}

double RotationAngle(const Eigen::Matrix3d& rotation) {
  return AngleAxisFromRotation(rotation).norm();
}

}  // namespace hoikit
