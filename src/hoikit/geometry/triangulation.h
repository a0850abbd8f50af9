// Linear triangulation of one point seen in N >= 2 views, and the angle between
// viewing rays. hoikit's one triangulator: the multi-view hands (multiview/) use it too.
//
// Inputs per view: cam_from_world as a 3x4 matrix [R | t] (x_in_cam = R x_in_world + t,
// metres) and the point's undistorted normalised image coordinates (x/z, y/z in the
// OpenCV camera frame: x right, y down, z forward). Reference: Hartley & Zisserman,
// "Multiple View Geometry", 2nd ed., §12.2, by one of its two linear methods:
//  - the homogeneous method (Eq. 12.1 stacked over N views) with the 3D conditioning
//    of §4.4, then Hartley & Sturm, "Triangulation" (CVIU 1997) §5.2, iterative-linear
//    reweighting by depth: as accurate as the maximum-likelihood point (the default);
//  - the inhomogeneous method: X = (x, 1), each equation scaled so that its 3-vector
//    part has unit norm, solved through the 3x3 normal equations. No SVD, so several
//    times cheaper, and less accurate on wide rigs: for hypotheses that a nonlinear
//    refinement follows (multiview/robust_point.h's RANSAC pairs).
//
// As GTSAM does, the result carries the reason when triangulation fails; a failed result
// never holds a NaN and its point is zero.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string_view>

#include "hoikit/geometry/rigid3.h"

namespace hoikit {

enum class TriangulationStatus {
  kSuccess,
  kTooFewViews,    // fewer than 2 views
  kInvalidInput,   // a camera matrix or an observation is not finite
  kDegenerate,     // no unique point: camera centres coincide, rays parallel (the
                   // point is at infinity), or the linear system has a 2-D null space
  kSmallRayAngle,  // largest angle between rays below TriangulationOptions::min_ray_angle
  kBehindCamera,   // depth <= TriangulationOptions::min_depth in some view
};

// "success", "too few views", ... for summaries and logs.
std::string_view ToString(TriangulationStatus status);

enum class LinearTriangulationMethod {
  kConditionedDlt,   // homogeneous, conditioned, reweighted (reweighting_iterations)
  kNormalEquations,  // inhomogeneous, through the normal equations
};

struct TriangulationOptions {
  LinearTriangulationMethod method = LinearTriangulationMethod::kConditionedDlt;
  // Smallest accepted depth (z in the camera frame, metres) of the point in every view.
  // 0 rejects points on or behind any camera's image plane.
  double min_depth = 0.0;
  // Smallest accepted triangulation angle (radians): the largest angle, at the point,
  // between the directions to two camera centres. 0 accepts any finite point; callers
  // that need depth accuracy use 1-2 degrees (COLMAP's default is 1.5 degrees).
  double min_ray_angle = 0.0;
  // Re-solves of the linear system with each view weighted by 1 / depth (Hartley &
  // Sturm's iterative-linear method), which brings the DLT point to within a few
  // percent of the maximum-likelihood one in mean squared error; 0 gives the plain DLT,
  // which weights far views by depth^2 and loses ~30 % on wide rigs. kConditionedDlt
  // only.
  int reweighting_iterations = 3;

  // Throws hoikit::Error (kUsage): min_depth >= 0, 0 <= min_ray_angle < pi,
  // reweighting_iterations >= 0.
  void Check() const;
};

struct TriangulationResult {
  TriangulationStatus status = TriangulationStatus::kTooFewViews;
  Eigen::Vector3d point_in_world = Eigen::Vector3d::Zero();  // metres; zero unless ok()
  // Largest angle at the point between the directions to two camera centres, radians in
  // [0, pi]; 0 unless the linear solve produced a finite point.
  double max_ray_angle = 0.0;
  // Root-mean-square reprojection error over the views in normalised image units
  // (multiply by the focal length for pixels); 0 unless ok().
  double rms_reprojection_error = 0.0;

  bool ok() const { return status == TriangulationStatus::kSuccess; }
};

// Triangulates one point. cams_from_world[i] observes the point at
// points_normalised[i]. Throws hoikit::Error (kInternal) when the two spans differ in
// size (a programmer's mistake); every data problem is a status instead.
TriangulationResult TriangulatePoint(
    std::span<const Eigen::Matrix<double, 3, 4>> cams_from_world,
    std::span<const Eigen::Vector2d> points_normalised,
    const TriangulationOptions& options = {});
TriangulationResult TriangulatePoint(std::span<const Rigid3d> cams_from_world,
                                     std::span<const Eigen::Vector2d> points_normalised,
                                     const TriangulationOptions& options = {});

// The point alone, for inner loops (RANSAC hypotheses, subsets of views): what
// TriangulatePoint does without its diagnostics (ray angle, reprojection error) and
// without the min_ray_angle test. kSuccess with *point_in_world set, or the failure
// status (*point_in_world untouched). Throws as TriangulatePoint does.
TriangulationStatus TriangulateLinearPoint(
    std::span<const Eigen::Matrix<double, 3, 4>> cams_from_world,
    std::span<const Eigen::Vector2d> points_normalised, const TriangulationOptions& options,
    Eigen::Vector3d* point_in_world);

// Angle between two directions (need not be unit), radians in [0, pi]; accurate for
// tiny angles (atan2 form). 0 when either is zero.
double RayAngle(const Eigen::Vector3d& direction_a, const Eigen::Vector3d& direction_b);

// Triangulation angle at point_in_world between the rays to two camera centres (in the
// world frame, metres), radians in [0, pi].
double TriangulationAngle(const Eigen::Vector3d& center_a_in_world,
                          const Eigen::Vector3d& center_b_in_world,
                          const Eigen::Vector3d& point_in_world);

// The camera centre in the world frame of cam_from_world = [R | t]: -R^T t.
Eigen::Vector3d CameraCenterInWorld(const Eigen::Matrix<double, 3, 4>& cam_from_world);

}  // namespace hoikit
