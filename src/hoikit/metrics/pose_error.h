// 6-DoF object pose errors with BOP's conventions (bop_toolkit_lib/pose_error.py):
// ADD (`add`): mean distance between the model points under the two poses; ADD-S
// (`adi`): for every ground-truth-posed point the distance to the nearest
// estimate-posed point, averaged; rotation error (`re`, seed 003 Eq. 12): the geodesic
// angle arccos((tr(R_est R_gt^-1) - 1) / 2), clamped; translation error (`te`).
// Rotations are matrices as given in the files (not re-orthonormalised); translations
// and points in metres.
#pragma once

#include <Eigen/Core>

#include "hoikit/metrics/nearest_neighbor.h"

namespace hoikit::metrics {

// x_in_cam = rotation * x_in_model + translation (BOP's cam_R_m2c, cam_t_m2c).
struct ObjectPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  bool AllFinite() const { return rotation.allFinite() && translation.allFinite(); }
};

// Model points with their KD-tree, built once per object and shared by every pose.
class ObjectModelPoints {
 public:
  explicit ObjectModelPoints(const Eigen::Matrix3Xd& points_in_model);
  const Eigen::Matrix3Xd& points() const { return points_; }
  const PointIndex& index() const { return index_; }

 private:
  Eigen::Matrix3Xd points_;
  PointIndex index_;
};

double AddError(const ObjectPose& est, const ObjectPose& gt,
                const Eigen::Matrix3Xd& points_in_model);

// ADD-S through the model's KD-tree: the nearest estimate-posed point to
// R_gt x_j + t_gt is found in the model frame as the nearest model point to
// R_est^T (R_gt x_j + t_gt - t_est) (distances are invariant under the rigid map), so
// the tree is built once per model. Equal to AddSBruteForce up to rounding.
double AddSError(const ObjectPose& est, const ObjectPose& gt,
                 const ObjectModelPoints& model);

// The literal O(n^2) definition, for tests.
double AddSBruteForce(const ObjectPose& est, const ObjectPose& gt,
                      const Eigen::Matrix3Xd& points_in_model);

double RotationErrorRad(const Eigen::Matrix3d& r_est, const Eigen::Matrix3d& r_gt);
double TranslationError(const Eigen::Vector3d& t_est, const Eigen::Vector3d& t_gt);

// ADD(-S)-0.1D: correct when `error` < fraction * diameter (strictly).
bool AddCorrect(double error, double diameter, double fraction = 0.1);

// Largest distance between two points of the set (BOP's model diameter), exact.
double ModelDiameter(const Eigen::Matrix3Xd& points);

}  // namespace hoikit::metrics
