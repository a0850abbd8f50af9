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

Eigen::VectorXd MinimumNormForces(const std::vector<Contact>& contacts,
                                  const MassProperties& mass, const Eigen::VectorXd& w,
                                  const GraspForceOptions& options) {
  const int n = static_cast<int>(contacts.size());
  Eigen::MatrixXd g(6, 3 * n);
  for (int i = 0; i < n; ++i) {
    g.block<3, 3>(0, 3 * i).setIdentity();
    g.block<3, 3>(3, 3 * i) = Skew(contacts[i].point_in_object - mass.com_in_object);
  }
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
  return load + internal;
}

Eigen::VectorXd SpringForces(const std::vector<Contact>& contacts,
                             const MassProperties& mass, const Eigen::VectorXd& w_g,
                             const GraspForceOptions& options) {
  const int n = static_cast<int>(contacts.size());
  std::vector<Eigen::Matrix3d> k(n);
  std::vector<Eigen::Matrix<double, 3, 6>> j(n);
  Eigen::Matrix<double, 6, 6> stiffness = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d nrm = contacts[i].normal_in_object.normalized();
    const bool thumb = i == 0;
    const double kn =
        thumb ? options.thumb_normal_stiffness : options.finger_normal_stiffness;
    const double kt =
        thumb ? options.thumb_tangential_stiffness : options.finger_tangential_stiffness;
    k[i] = kn * nrm * nrm.transpose() +
           kt * (Eigen::Matrix3d::Identity() - nrm * nrm.transpose());
    j[i].leftCols<3>().setIdentity();
    j[i].rightCols<3>() = -Skew(contacts[i].point_in_object - mass.com_in_object);
    stiffness += j[i].transpose() * k[i] * j[i];
  }
  const Eigen::Vector3d preload =
      options.squeeze_n * contacts[0].normal_in_object.normalized();
  const Eigen::Matrix<double, 6, 1> w_s = j[0].transpose() * preload;
  const Eigen::Matrix<double, 6, 1> xi = stiffness.ldlt().solve(w_g + w_s);
  Eigen::VectorXd f(3 * n);
  for (int i = 0; i < n; ++i) {
    f.segment<3>(3 * i) = -k[i] * (j[i] * xi);
  }
  f.segment<3>(0) += preload;
  return f;
}

}  // namespace

void GraspForceOptions::Check() const {
  HOIKIT_CHECK_OPTION(GraspForceOptions, squeeze_n, squeeze_n >= 0);
  HOIKIT_CHECK_OPTION(GraspForceOptions, noise_n, noise_n >= 0);
  HOIKIT_CHECK_OPTION(GraspForceOptions, range_n, range_n > 0);
  HOIKIT_CHECK_OPTION(GraspForceOptions, gravity, gravity > 0);
  HOIKIT_CHECK_OPTION(GraspForceOptions, finger_normal_stiffness,
                      finger_normal_stiffness > 0);
  HOIKIT_CHECK_OPTION(GraspForceOptions, finger_tangential_stiffness,
                      finger_tangential_stiffness > 0);
  HOIKIT_CHECK_OPTION(GraspForceOptions, thumb_normal_stiffness,
                      thumb_normal_stiffness > 0);
  HOIKIT_CHECK_OPTION(GraspForceOptions, thumb_tangential_stiffness,
                      thumb_tangential_stiffness >= 0);
}

GraspForces SolveGraspForces(const std::vector<Contact>& contacts,
                             const MassProperties& mass,
                             const Eigen::Vector3d& gravity_dir_in_object,
                             const GraspForceOptions& options, Rng* rng) {
  options.Check();
  const int n = static_cast<int>(contacts.size());
  Eigen::VectorXd w(6);
  w.head<3>() = -mass.mass_kg * options.gravity * gravity_dir_in_object.normalized();
  w.tail<3>().setZero();
  const Eigen::VectorXd f = options.model == ContactModel::kSprings
                                ? SpringForces(contacts, mass, -w, options)
                                : MinimumNormForces(contacts, mass, w, options);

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

const char* ContactModelName(ContactModel model) {
  return model == ContactModel::kSprings ? "springs" : "min-norm";
}

std::optional<ContactModel> ContactModelFromName(const std::string& name) {
  if (name == "springs") return ContactModel::kSprings;
  if (name == "min-norm") return ContactModel::kMinimumNorm;
  return std::nullopt;
}

}  // namespace hoikit
