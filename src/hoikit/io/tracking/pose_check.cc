#include "hoikit/io/tracking/pose_check.h"

#include <Eigen/LU>
#include <cmath>

#include "hoikit/core/error.h"

namespace hoikit {

Rigid3d ReadRigidMatrix(const YamlNode& node, const std::string& key) {
  const Eigen::Matrix4d m = node.Matrix(key, 4, 4);
  if (m(3, 0) != 0.0 || m(3, 1) != 0.0 || m(3, 2) != 0.0 || m(3, 3) != 1.0) {
    node.Fail(key, "the last row of a rigid transform must be 0 0 0 1");
  }
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  const double orthonormality = (r.transpose() * r - Eigen::Matrix3d::Identity()).norm();
  // 1e-6 admits matrices printed with 7+ significant digits; anything worse is not a
  // rotation but a scaled or sheared matrix.
  if (!(orthonormality < 1e-6) || !(r.determinant() > 0.0)) {
    node.Fail(key,
              "the upper-left 3x3 block is not a rotation (|R^T R - I| = " +
                  std::to_string(orthonormality) +
                  ", det = " + std::to_string(r.determinant()) + ")",
              "poses are target_from_source [R t; 0 0 0 1] with R orthonormal");
  }
  return Rigid3d::FromMatrix(m);
}

void WriteRigidMatrix(YamlWriter& w, const std::string& key, const Rigid3d& pose) {
  const Eigen::Matrix4d m = pose.ToMatrix4();
  if (!m.allFinite() || !std::isfinite(pose.rotation.norm()) ||
      std::abs(pose.rotation.norm() - 1.0) > 1e-6) {
    throw Error(ErrorKind::kInternal,
                "refusing to write a pose that is not finite or not a unit quaternion",
                {w.path().string(), 0, key});
  }
  w.Matrix(key, m);
}

}  // namespace hoikit
