#include "hoikit/physics/equilibrium_check.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"

namespace hoikit {
namespace {

// The pseudo-inverse of a symmetric positive semi-definite matrix, dropping
// eigenvalues below `tol` times the largest.
Eigen::MatrixXd PseudoInverseSpd(const Eigen::MatrixXd& c, double tol) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(c);
  const Eigen::VectorXd d = eig.eigenvalues();
  const double cut = tol * std::max(d.maxCoeff(), 0.0);
  Eigen::VectorXd inv = Eigen::VectorXd::Zero(d.size());
  for (Eigen::Index i = 0; i < d.size(); ++i) {
    if (d(i) > cut && d(i) > 0) inv(i) = 1.0 / d(i);
  }
  return eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
}

StepEquilibrium CheckStep(const GraspStep& step, const MassProperties& body,
                          const EquilibriumOptions& options) {
  const int n = static_cast<int>(step.contacts.size());
  if (n < 2) {
    ThrowBadInput("step " + std::to_string(step.step) + " has " + std::to_string(n) +
                  " contacts; a grasp needs two at least");
  }
  const double inv_l = 1.0 / options.length_scale_m;
  StepEquilibrium out;
  out.step = step.step;
  // The weighted wrench (force; torque about the CoM / L) of the normal forces and of
  // gravity, its sensitivity to each reading, and the friction directions.
  Eigen::Matrix<double, 6, 1> r;
  r.head<3>() = body.mass_kg * step.gravity_in_object;
  r.tail<3>().setZero();
  Eigen::MatrixXd a(6, n), f(6, 2 * n);
  for (int i = 0; i < n; ++i) {
    const ContactReading& c = step.contacts[i];
    const Eigen::Vector3d nrm = c.normal_in_object.normalized();
    const Eigen::Vector3d arm = c.point_in_object - body.com_in_object;
    a.col(i) << nrm, inv_l * arm.cross(nrm);
    r += c.normal_n * a.col(i);
    Eigen::Vector3d u, v;
    TangentBasis(nrm, &u, &v);
    const double push = std::max(c.normal_n, 0.0);  // a lost contact gives no friction
    if (c.normal_n <= 0) out.lost_contact = true;
    f.col(2 * i) << push * u, push * inv_l * arm.cross(u);
    f.col(2 * i + 1) << push * v, push * inv_l * arm.cross(v);
  }
  // Friction ratios by the truncated SVD: a direction that moves the wrench by less
  // than friction_rank_tolerance of the strongest is not used (reaching along it, e.g.
  // the normals' direction through the slight tilt of tracked contacts, would take
  // many times the normal force).
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(f, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  int rank = 0;
  while (rank < sv.size() && sv(rank) > options.friction_rank_tolerance * sv(0)) ++rank;
  const Eigen::MatrixXd ur = svd.matrixU().leftCols(rank);
  const Eigen::VectorXd s =
      -svd.matrixV().leftCols(rank) * (sv.head(rank).cwiseInverse().asDiagonal() *
                                       (ur.transpose() * r));
  const Eigen::Matrix<double, 6, 1> e = r + f * s;
  out.residual_force_n = e.head<3>();
  out.residual_torque_nm = options.length_scale_m * e.tail<3>();
  // The residual is r projected off the friction's range: its noise is the readings'
  // noise projected the same way.
  const Eigen::MatrixXd projector = Eigen::MatrixXd::Identity(6, 6) - ur * ur.transpose();
  const Eigen::MatrixXd noise = projector * a * options.reading_sigma_n;
  const Eigen::MatrixXd cov = noise * noise.transpose();
  out.residual_sigma = std::sqrt(std::max(0.0, e.dot(PseudoInverseSpd(cov, 1e-6) * e)));
  for (int i = 0; i < n; ++i) {
    const double ratio = step.contacts[i].normal_n > 0 ? s.segment<2>(2 * i).norm() : 0.0;
    out.friction_needed.push_back(ratio);
    out.max_friction_needed = std::max(out.max_friction_needed, ratio);
  }
  out.misread = out.residual_sigma > options.max_residual_sigma;
  out.slipped = out.max_friction_needed > options.friction_coefficient;
  return out;
}

}  // namespace

void EquilibriumOptions::Check() const {
  HOIKIT_CHECK_OPTION(EquilibriumOptions, reading_sigma_n, reading_sigma_n > 0);
  HOIKIT_CHECK_OPTION(EquilibriumOptions, max_residual_sigma, max_residual_sigma > 0);
  HOIKIT_CHECK_OPTION(EquilibriumOptions, friction_coefficient, friction_coefficient > 0);
  HOIKIT_CHECK_OPTION(EquilibriumOptions, length_scale_m, length_scale_m > 0);
  HOIKIT_CHECK_OPTION(EquilibriumOptions, friction_rank_tolerance,
                      friction_rank_tolerance > 0 && friction_rank_tolerance < 1);
}

EquilibriumCheck CheckEquilibrium(const std::vector<GraspStep>& steps,
                                  const MassProperties& body,
                                  const EquilibriumOptions& options) {
  options.Check();
  EquilibriumCheck out;
  for (const GraspStep& step : steps) {
    out.steps.push_back(CheckStep(step, body, options));
    const StepEquilibrium& s = out.steps.back();
    out.inconsistent += s.Consistent() ? 0 : 1;
    out.max_residual_sigma = std::max(out.max_residual_sigma, s.residual_sigma);
    out.max_friction_needed = std::max(out.max_friction_needed, s.max_friction_needed);
  }
  return out;
}

}  // namespace hoikit
