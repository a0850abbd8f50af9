// The covariance of a keypoint pose (keypoint_pose.h, step 5): Σ = s² (JᵀJ)⁻¹ with J the
// Jacobian of the whitened residuals over (δθ, δt) at the solution
// (keypoint_refinement.h), s² = max(1, χ² / (2n − 6)) the a-posteriori variance factor
// (1 when there is no redundancy). Gauss–Newton's approximation: exact for residuals
// linear in the parameters, close when the noise is small against the object's image.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace hoikit {

struct PoseCovariance {
  Eigen::Matrix<double, 6, 6> covariance;  // (δθ rad, δt m)
  double variance_factor = 1.0;            // s²
};

// nullopt when JᵀJ is singular (the keypoints do not determine the pose).
// `chi2` = Σ |r_i|² at the solution, `jacobian` 2n × 6.
std::optional<PoseCovariance> CovarianceFromJacobian(const Eigen::MatrixXd& jacobian,
                                                     double chi2);

// sqrt(trace) of the 3×3 block at (k, k): the RMS magnitude of that error vector.
double BlockSigma(const Eigen::Matrix<double, 6, 6>& covariance, int k);

}  // namespace hoikit
