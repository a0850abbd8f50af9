// 6-DoF object pose errors with BOP's conventions (bop_toolkit_lib/pose_error.py):
// ADD (`add`): mean distance between the model points under the two poses; ADD-S
// (`adi`): for every ground-truth-posed point the distance to the nearest
// estimate-posed point, averaged; rotation error (`re`, seed 003 Eq. 12): the geodesic
// angle arccos((tr(R_est R_gt^-1) - 1) / 2), clamped; translation error (`te`).
// Rotations are matrices as given in the files (not re-orthonormalised); translations
// and points in metres.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hoikit/metrics/nearest_neighbor.h"

namespace hoikit {

// x_in_cam = rotation * x_in_model + translation (BOP's cam_R_m2c, cam_t_m2c).
struct ObjectPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  bool AllFinite() const { return rotation.allFinite() && translation.allFinite(); }
};

// Model points with their KD-tree and a k-nearest-neighbour graph, built once per
// object and shared by every pose.
class ObjectModelPoints {
 public:
  explicit ObjectModelPoints(const Eigen::Matrix3Xd& points_in_model);
  const Eigen::Matrix3Xd& points() const { return points_; }
  const PointIndex& index() const { return index_; }
  // The 8 nearest other model points of model point i.
  const std::vector<int>& neighbors(int i) const { return neighbors_[i]; }
  // Distance from model point i to the farthest of those neighbours (+inf when they
  // are all the other points): no point outside the list is closer to i.
  double neighbor_radius(int i) const { return neighbor_radius_[i]; }
  // A breadth-first order of the points over the neighbour graph, and for each point
  // one neighbour that comes before it (-1 for the first of each component): queries
  // made in this order can start where an adjacent query ended.
  const std::vector<int>& order() const { return order_; }
  int parent(int i) const { return parent_[i]; }

 private:
  Eigen::Matrix3Xd points_;
  PointIndex index_;
  std::vector<std::vector<int>> neighbors_;
  std::vector<double> neighbor_radius_;
  std::vector<int> order_;
  std::vector<int> parent_;
};

double AddError(const ObjectPose& est, const ObjectPose& gt,
                const Eigen::Matrix3Xd& points_in_model);

// ADD-S through the model's KD-tree: the nearest estimate-posed point to
// R_gt x_j + t_gt is found in the model frame as the nearest model point to
// R_est^T (R_gt x_j + t_gt - t_est) (distances are invariant under the rigid map), so
// the tree is built once per model. Each search starts from the best point of a greedy
// walk on the neighbour graph from x_j. When the walk ends at a point a with
// 2 d(q, a) <= the radius of a's neighbour list, no other point can be closer
// (|q - y| >= |a - y| - d >= d), so no search is needed; otherwise d bounds (and
// prunes) the exact KD-tree search. Equal to AddSBruteForce up to rounding.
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

}  // namespace hoikit
