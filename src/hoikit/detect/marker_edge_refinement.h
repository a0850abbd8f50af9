// Subpixel corners of a square fiducial (a dark square with a light surround, ArUco,
// AprilTag) from its four edges rather than from the corner neighbourhoods.
//
// cornerSubPix on the outer corner of a marker looks at a window around the corner;
// whatever else falls in that window (the edge of the cube the marker is printed on,
// a neighbouring panel, a finger) pulls the corner by pixels, and on small or oblique
// markers no window size is both large enough for precision and small enough to
// stay clean. Here each side is measured away from the corners:
//  1. Along every side, at about one sample per pixel and keeping clear of the
//     corners, the intensity profile across the side is searched for its strongest
//     dark-to-light step going outwards (the marker border's outer edge; the edges of
//     a light margin or of the marker's inner cells step the other way, so they are
//     never taken), located to subpixel by the area balance of the profile around
//     it (exact for a symmetric blur at any subpixel phase, where a parabola through
//     interpolated derivative samples is pulled by up to ~0.15 px).
//  2. The edge points are mapped to undistorted normalised coordinates when the
//     camera is known (a straight edge is straight there, whatever the lens), and a
//     line is fitted to them by total least squares, trimming outliers (occluded or
//     cluttered stretches) by the median absolute deviation.
//  3. Each corner is the intersection of its two sides' lines, mapped back to pixels;
//     the whole procedure is repeated once with the samples placed on the fitted
//     edges and a narrower search.
// Without a camera the lines are fitted in pixels (exact for a distortion-free lens;
// on a strongly distorted lens the side's curvature then biases the corners).
//
// The fit also gives each corner's 1-sigma position uncertainty from the scatter of
// the edge points about the lines, which the pose solvers use as weights.
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>

#include "hoikit/camera/camera.h"

namespace hoikit {

struct MarkerEdgeRefinementOptions {
  // Half-range (pixels) of the first search across each side around the initial
  // corners' chord; the second pass searches narrow_search_px around the fitted edge.
  // Both are further limited to 40 % of the border's width in the image (a marker is
  // border_cells + inner cells wide), so the search never reaches the inner cells.
  double search_px = 3.0;
  double narrow_search_px = 1.5;
  // Edge samples keep this far from each corner: at least corner_margin_px pixels
  // and corner_margin_fraction of the side (the two sides' blurs meet at a corner).
  double corner_margin_px = 3.0;
  double corner_margin_fraction = 0.08;
  // Cells across the marker, border included (ArUco DICT_4X4_*: 4 + 2 = 6).
  int cells = 6;
  // An edge sample needs a step of at least this many grey levels per pixel.
  double min_gradient = 4.0;
  int min_points_per_side = 5;
  // The refined corners are refused (the caller keeps its own) when one moves further
  // than this from the initial estimate (pixels), or when a corner falls outside the
  // image.
  double max_shift_px = 4.0;

  void Check() const;
};

struct MarkerEdgeRefinement {
  bool ok = false;
  std::array<Eigen::Vector2d, 4> corners_px;  // ArUco order, when ok
  // 1-sigma position uncertainty of each corner (pixels, the RMS of the major and
  // minor axes of its covariance) from the edge points' scatter about the lines.
  std::array<double, 4> corner_sigma_px{};
  std::array<int, 4> points_per_side{};  // inlier edge points, side k = corner k..k+1
};

// Refines `initial_px` (ArUco order: the marker's corners, dark inside) in `gray`
// (8-bit, one channel). `camera` may be nullptr (lines fitted in pixels).
MarkerEdgeRefinement RefineMarkerCornersFromEdges(
    const cv::Mat& gray, const Camera* camera,
    const std::array<Eigen::Vector2d, 4>& initial_px,
    const MarkerEdgeRefinementOptions& options);

}  // namespace hoikit
