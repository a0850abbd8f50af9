// The confidence-weighted robust refinement of a pose from 2D–3D keypoint matches
// (keypoint_pose.h, step 3): residual r_i = w_i (project(R x_i + t) − u_i) with
// w_i = confidence_i / sigma_px, minimised over a perturbation (δθ, δt) of a start
// pose, x_in_cam = exp([δθ]×) R0 x + t0 + δt, so the rotation needs no manifold and
// the Jacobian at zero is exact (ceres/rotation.h). One residual block per keypoint,
// so the robust loss acts on each keypoint's 2D error norm.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/geometry/rigid3.h"
#include "hoikit/object_pose/keypoint_pose.h"

namespace hoikit {

struct KeypointMatch {
  Eigen::Vector3d x_in_object = Eigen::Vector3d::Zero();  // metres
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();        // observed, pixels
  double weight = 1.0;  // 1 / σ of this keypoint, 1/pixels (confidence / sigma_px)
};

// |r_i| per match at `cam_from_object` (σ units); +inf for a point behind the camera.
std::vector<double> WhitenedResidualNorms(const Camera& camera,
                                          const std::vector<KeypointMatch>& matches,
                                          const Rigid3d& cam_from_object);

// Σ ρ(|r_i|²) with the loss (Ceres's definitions: Cauchy ρ(s) = a² log(1 + s/a²),
// Huber ρ(s) = s for s ≤ a², 2a√s − a² beyond; none: s), a = `scale`.
double RobustCost(const std::vector<double>& residual_norms, RobustLoss loss,
                  double scale);

// Levenberg–Marquardt from `start` (Ceres, dense QR). nullopt when the solver found no
// usable solution (a point behind the camera at every trial step, non-finite cost).
std::optional<Rigid3d> RefineKeypointPose(const Camera& camera,
                                          const std::vector<KeypointMatch>& matches,
                                          const Rigid3d& start, RobustLoss loss,
                                          double scale, int max_iterations);

// The 2n × 6 Jacobian of the whitened residuals with respect to (δθ, δt) at
// `cam_from_object` (autodiff, the refinement's own residual), for the covariance.
Eigen::MatrixXd KeypointJacobian(const Camera& camera,
                                 const std::vector<KeypointMatch>& matches,
                                 const Rigid3d& cam_from_object);

}  // namespace hoikit
