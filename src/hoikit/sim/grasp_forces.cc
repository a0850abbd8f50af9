#include "hoikit/sim/grasp_forces.h"

#include <Eigen/Dense>
#include <algorithm>

#include "hoikit/core/check.h"

namespace hoikit {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

}  // namespace

void GraspForceOptions::Check() const {
  HOIKIT_CHECK_OPTION(GraspForceOptions, squeeze_n, squeeze_n >= 0);
  HOIKIT_CHECK_OPTION(GraspForceOptions, noise_n, noise_n >= 0);
  HOIKIT_CHECK_OPTION(GraspForceOptions, range_n, range_n > 0);
  HOIKIT_CHECK_OPTION(GraspForceOptions, gravity, gravity > 0);
}

GraspForces SolveGraspForces(const std::vector<Contact>& contacts,
                             const MassProperties& mass,
                             const Eigen::Vector3d& gravity_dir_in_object,
                             const GraspForceOptions& options, Rng* rng) {
  options.Check();
  const int n = static_cast<int>(contacts.size());
  Eigen::MatrixXd g(6, 3 * n);
  for (int i = 0; i < n; ++i) {
    g.block<3, 3>(0, 3 * i).setIdentity();
    g.block<3, 3>(3, 3 * i) = Skew(contacts[i].point_in_object - mass.com_in_object);
  }
  Eigen::VectorXd w(6);
  w.head<3>() = -mass.mass_kg * options.gravity * gravity_dir_in_object.normalized();
  w.tail<3>().setZero();
  // G has full row rank for three or more non-collinear contacts; the pseudo-inverse
  // through the complete orthogonal decomposition is exact for that case.
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(g);
  const Eigen::MatrixXd pinv = cod.pseudoInverse();
  const Eigen::VectorXd load = pinv * w;
  Eigen::VectorXd pinch(3 * n);
  for (int i = 0; i < n; ++i) {
    const double share = (i == 0) ? 1.0 : 1.0 / std::max(1, n - 1);  // thumb first
    pinch.segment<3>(3 * i) = options.squeeze_n * share * contacts[i].normal_in_object;
  }
  const Eigen::VectorXd internal =
      pinch - pinv * (g * pinch);  // projection onto the null space of G
  const Eigen::VectorXd f = load + internal;

  GraspForces out;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d fi = f.segment<3>(3 * i);
    out.force_in_object.push_back(fi);
    const double normal = fi.dot(contacts[i].normal_in_object);
    out.normal_n.push_back(normal);
    const double noisy =
        normal + (options.noise_n > 0 ? options.noise_n * rng->Normal() : 0);
    out.reading_n.push_back(std::clamp(noisy, 0.0, options.range_n));
  }
  return out;
}

}  // namespace hoikit
