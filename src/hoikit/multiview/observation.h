// One 2D detection of one 3D point in one view, ready for triangulation: the pixel as
// detected, its undistorted normalised coordinates and the detector's score.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>

#include "hoikit/multiview/view_set.h"

namespace hoikit {

// Views per point are tracked in 64-bit masks (bit i = i-th observation of the point).
inline constexpr int kMaxViewsPerPoint = 64;

struct ViewObservation {
  int view = 0;                                          // index into ViewSet::views
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();       // detection, pixels
  Eigen::Vector2d normalised = Eigen::Vector2d::Zero();  // undistorted (X/Z, Y/Z)
  double score = 1.0;  // detector confidence in (0, 1]; the refinement's weight
};

// Builds an observation, undistorting `pixel` with the view's camera. False when the
// pixel is not finite or cannot be undistorted (outside the lens model's valid region).
bool MakeObservation(const ViewSet& views, int view, const Eigen::Vector2d& pixel,
                     double score, ViewObservation* observation);

// Linear triangulation of the observations whose bit is set in `mask`, from their
// undistorted normalised coordinates: geometry/triangulation.h's
// TriangulateLinearPoint by the inhomogeneous method (normal equations; the cheap one,
// as a nonlinear refinement follows). False when fewer than two are used, the
// geometry is degenerate, or the point is not `min_depth` metres in front of every
// used view.
bool TriangulateLinear(const ViewSet& views,
                       std::span<const ViewObservation> observations, std::uint64_t mask,
                       Eigen::Vector3d* point_in_rig, double min_depth = 1e-3);

inline int PopCount(std::uint64_t mask) { return __builtin_popcountll(mask); }

}  // namespace hoikit
