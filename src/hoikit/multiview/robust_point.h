// Robust triangulation of one 3D point from its 2D detections in several views, with a
// validity flag per view (seed 003 C.2, Eq. 3, valid_c[i]).
//
// RANSAC (the default): each hypothesis is a pair of views triangulated linearly in
// undistorted normalised coordinates (observation.h); it is projected into every view
// with the full lens model, and views within the inlier radius (seed 003: 30 px)
// support it. The hypothesis with the most support wins, ties going to the smaller
// total error. All pairs are tried when there are few, otherwise pairs are drawn in a
// seeded random order until the standard RANSAC bound (Fischler & Bolles 1981) says
// that a better pair is unlikely. The winner's supporting views are then refined by
// weighted nonlinear least squares (refine_point.h) and re-classified against the
// refined point until the set is stable; the views outside it are invalid.
//
// Best subset (aniposelib's triangulate_possible, for comparison): every subset of
// views, largest first, is triangulated linearly; the first size whose best subset has
// a mean reprojection error below a threshold wins; that subset is refined and is the
// valid set. Exhaustive, hence slow beyond ~10 views.
//
// A point with fewer than two valid views is missing: its status says why and its
// coordinates are zero, never NaN.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <string_view>

#include "hoikit/multiview/observation.h"
#include "hoikit/multiview/refine_point.h"
#include "hoikit/multiview/view_set.h"

namespace hoikit {

enum class RobustMethod { kRansac, kBestSubset };
std::string_view ToString(RobustMethod method);  // "ransac" / "subset"
// Parses "ransac" / "subset"; false when unknown.
bool ParseRobustMethod(std::string_view name, RobustMethod* method);

enum class PointStatus {
  kOk,
  kTooFewViews,  // fewer than two usable detections
  kNoConsensus,  // no hypothesis is supported by two views (or every solve failed)
};
std::string_view ToString(PointStatus status);

struct RobustTriangulationOptions {
  RobustMethod method = RobustMethod::kRansac;
  // Pixels; a view supports a point when its detection is closer than this to the
  // point's projection (seed 003 Eq. 3: 30 px on TACO's 4096 x 3000 images).
  double inlier_radius_px = 30.0;
  // RANSAC: all pairs are tried when there are at most this many (8 views), otherwise
  // pairs are drawn at random.
  int exhaustive_pairs = 28;
  // RANSAC: most hypotheses per point when drawing at random.
  int max_hypotheses = 64;
  // RANSAC: probability that an all-inlier pair was drawn before stopping early.
  double confidence = 0.999;
  // Pairs whose rays meet at less than this angle (radians) give no hypothesis: the
  // depth of a near-parallel pair is too uncertain to judge the other views.
  double min_ray_angle = 0.02;
  // Smallest depth (metres) of a hypothesis in its two views.
  double min_depth = 1e-3;
  // Refine the winning point on its valid views; without it the point is the linear
  // triangulation of all valid views.
  bool refine = true;
  PointRefinementOptions refinement;
  // Rounds of refine-then-reclassify after the winning hypothesis.
  int max_rounds = 4;
  // Best subset: largest accepted mean reprojection error of a subset, pixels.
  double subset_max_error_px = 10.0;
  // Best subset: most subsets tried per point (the search stops there).
  int max_subsets = 5000;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct RobustPoint {
  PointStatus status = PointStatus::kTooFewViews;
  Eigen::Vector3d point_in_rig = Eigen::Vector3d::Zero();  // metres; zero unless ok()
  // Bit i set: observation i is valid (seed 003 valid_c[i]).
  std::uint64_t valid = 0;
  int num_valid = 0;
  // Mean distance between the valid detections and the point's projections, pixels;
  // 0 unless ok().
  double reprojection_error_px = 0.0;
  int num_hypotheses = 0;  // pairs (or subsets) evaluated

  bool ok() const { return status == PointStatus::kOk; }
};

// Triangulates one point. At most kMaxViewsPerPoint observations (an assertion).
// `stream` seeds the random pair order, so results do not depend on thread order.
RobustPoint TriangulateRobust(const ViewSet& views,
                              std::span<const ViewObservation> observations,
                              const RobustTriangulationOptions& options,
                              std::uint64_t stream = 0);

// The two methods, as TriangulateRobust chooses by options.method.
RobustPoint TriangulateRansac(const ViewSet& views,
                              std::span<const ViewObservation> observations,
                              const RobustTriangulationOptions& options,
                              std::uint64_t stream = 0);
RobustPoint TriangulateBestSubset(const ViewSet& views,
                                  std::span<const ViewObservation> observations,
                                  const RobustTriangulationOptions& options);

// The refine-and-reclassify stage alone, starting from `start_in_rig`, with a radius
// per view (pixels, indexed by ViewObservation::view). Used for a second, tighter
// classification once the detector's noise is known (batch_triangulation.h).
RobustPoint ClassifyAndRefine(const ViewSet& views,
                              std::span<const ViewObservation> observations,
                              const Eigen::Vector3d& start_in_rig,
                              std::span<const double> radius_px_per_view,
                              const RobustTriangulationOptions& options);

// Distance (pixels) between observation i's detection and the projection of
// point_in_rig; +infinity when the point is not in front of the view.
double ReprojectionErrorPx(const ViewSet& views, const ViewObservation& observation,
                           const Eigen::Vector3d& point_in_rig);

}  // namespace hoikit
