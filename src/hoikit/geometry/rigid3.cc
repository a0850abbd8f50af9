#include "hoikit/geometry/rigid3.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace hoikit {

Eigen::Matrix4d Rigid3d::ToMatrix4() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = RotationMatrix();
  m.topRightCorner<3, 1>() = translation;
  return m;
}

Rigid3d Rigid3d::FromMatrix(const Eigen::Matrix<double, 3, 4>& matrix) {
  const Eigen::Matrix3d m = matrix.leftCols<3>();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d r = svd.matrixU() * svd.matrixV().transpose();
  if (r.determinant() < 0) {
    Eigen::Matrix3d u = svd.matrixU();
    u.col(2) *= -1;
    r = u * svd.matrixV().transpose();
  }
  return Rigid3d(r, matrix.col(3));
}

Rigid3d Rigid3d::FromMatrix(const Eigen::Matrix4d& matrix) {
  return FromMatrix(Eigen::Matrix<double, 3, 4>(matrix.topRows<3>()));
}

Rigid3d Rigid3d::Inverse() const {
  const Eigen::Quaterniond inv = rotation.conjugate();
  return Rigid3d(inv, -(inv * translation));
}

Rigid3d operator*(const Rigid3d& a_from_b, const Rigid3d& b_from_c) {
  return Rigid3d(a_from_b.rotation * b_from_c.rotation,
                 a_from_b.rotation * b_from_c.translation + a_from_b.translation);
}

Eigen::Vector3d operator*(const Rigid3d& target_from_source,
                          const Eigen::Vector3d& x_in_source) {
  return target_from_source.rotation * x_in_source + target_from_source.translation;
}

Rigid3d Interpolate(const Rigid3d& a, const Rigid3d& b, double t) {
  return Rigid3d(a.rotation.slerp(t, b.rotation),
                 (1.0 - t) * a.translation + t * b.translation);
}

double RotationDistance(const Rigid3d& a, const Rigid3d& b) {
  const Eigen::Quaterniond d = a.rotation.conjugate() * b.rotation;
  // atan2 form is accurate for tiny angles, unlike acos(w).
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

double TranslationDistance(const Rigid3d& a, const Rigid3d& b) {
  return (a.translation - b.translation).norm();
}

}  // namespace hoikit
