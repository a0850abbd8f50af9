#include "hoikit/object_pose/pose_covariance.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace hoikit {

std::optional<PoseCovariance> CovarianceFromJacobian(const Eigen::MatrixXd& jacobian,
                                                     double chi2) {
  const Eigen::Matrix<double, 6, 6> information = jacobian.transpose() * jacobian;
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(information);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return std::nullopt;
  const Eigen::Vector<double, 6> d = ldlt.vectorD();
  // Relative to the largest pivot, a pivot below 1e-12 is a direction the keypoints do
  // not constrain.
  if (d.minCoeff() <= 1e-12 * d.maxCoeff()) return std::nullopt;
  PoseCovariance result;
  result.covariance = ldlt.solve(Eigen::Matrix<double, 6, 6>::Identity());
  const int redundancy = static_cast<int>(jacobian.rows()) - 6;
  result.variance_factor = redundancy > 0 ? std::max(1.0, chi2 / redundancy) : 1.0;
  result.covariance *= result.variance_factor;
  if (!result.covariance.allFinite()) return std::nullopt;
  return result;
}

double BlockSigma(const Eigen::Matrix<double, 6, 6>& covariance, int k) {
  return std::sqrt(std::max(0.0, covariance.block<3, 3>(k, k).trace()));
}

}  // namespace hoikit
