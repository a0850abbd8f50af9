// The weighted least squares of a body's pose (body_pose.h steps 3 and 5): iteratively
// reweighted Levenberg-Marquardt over the selected corners, each whitened by its
// sigma with a Huber loss, and the pose covariance at the solution.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hoikit/geometry/rigid3.h"
#include "hoikit/tracking/body_pose.h"
#include "hoikit/tracking/body_pose_selection.h"

namespace hoikit {

// IRLS with a Huber loss on each corner's whitened residual, ceres::TinySolver LM per
// pass; a second, reweighted pass when any corner was down-weighted. Adds the LM
// iterations to *iterations. `initial` when nothing is selected or the step diverges.
Rigid3d RefineBodyPose(const std::vector<BodyView>& views, const BodyPoseSelection& sel,
                       const Rigid3d& initial, const BodyPoseOptions& options,
                       int* iterations);

// (J^T J)^-1 of the whitened, robustly weighted residuals at the pose, times the
// variance factor when it exceeds 1 (BodyPoseResult::covariance); false when the pose
// is not determined.
bool BodyPoseCovariance(const std::vector<BodyView>& views, const BodyPoseSelection& sel,
                        const Rigid3d& pose, const BodyPoseOptions& options,
                        Eigen::Matrix<double, 6, 6>* covariance, double* variance_factor);

}  // namespace hoikit
