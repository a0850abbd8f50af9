// Nonlinear refinement of one triangulated point on a chosen set of views: minimises
// the score-weighted squared reprojection error in pixels, with the full camera model
// (distortion included), by Ceres' small dense Levenberg-Marquardt solver
// (ceres::TinySolver with automatic derivatives; a whole ceres::Problem per point
// would cost more than the rest of the triangulation).
//
//   x* = argmin_x  sum_{i in mask} w_i || proj_i(x) - pixel_i ||^2,
//   w_i = score_i (or 1 without weighting).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>

#include "hoikit/multiview/observation.h"
#include "hoikit/multiview/view_set.h"

namespace hoikit {

struct PointRefinementOptions {
  // Levenberg-Marquardt iterations; from a linear start 3-5 suffice.
  int max_iterations = 10;
  // Weight each view by its detector score (seed 003 uses scores only to select;
  // weighting lets a confident view count more). False gives unit weights.
  bool weight_by_score = true;
  // Smallest depth (metres) of the refined point in every used view; a solution
  // closer than this (or behind a camera) is refused and the start point kept.
  double min_depth = 1e-3;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

// Refines *point_in_rig in place on the observations whose bit is set in `mask` (at
// least two). Returns false, leaving the point unchanged, when fewer than two views
// are used or the solution is not finite or not in front of every used view.
bool RefinePoint(const ViewSet& views, std::span<const ViewObservation> observations,
                 std::uint64_t mask, const PointRefinementOptions& options,
                 Eigen::Vector3d* point_in_rig);

}  // namespace hoikit
