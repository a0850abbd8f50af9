#include "hoikit/physics/grasp_statics.h"

#include <Eigen/Geometry>
#include <cmath>

namespace hoikit {

void TangentBasis(const Eigen::Vector3d& n, Eigen::Vector3d* u, Eigen::Vector3d* v) {
  // The coordinate axis least aligned with n, made orthogonal to it.
  const Eigen::Vector3d a =
      std::abs(n.x()) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  *u = (a - a.dot(n) * n).normalized();
  if (v != nullptr) *v = n.cross(*u);
}

}  // namespace hoikit
