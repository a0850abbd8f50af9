// Robust pose of a camera from square markers with known corners (seed 004 §5.2.1,
// which used cv::solvePnP on all markers at once). Here one marker's four corners give
// a hypothesis: IPPE (cv::solvePnPGeneric) returns the two poses that a planar square
// cannot tell apart, and each is scored on every marker observation (an MSAC cost
// with a pixel threshold), so a wrong flip, a misdetected marker or a marker that
// moved (on another body) cannot win. The best hypothesis is refined on its inliers.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/geometry/rigid3.h"

namespace hoikit {

// One detected marker matched to the map: its corners in the world (box) frame and in
// the image, both in ArUco order.
struct MarkerCorrespondence {
  int id = -1;
  std::array<Eigen::Vector3d, 4> corners_in_world;  // metres
  std::array<Eigen::Vector2d, 4> corners_px;        // pixels
  // The detector's 1-sigma corner error estimates (MarkerDetection), pixels; 0 =
  // unknown. Only the tracking solvers use them (as weights).
  std::array<double, 4> corner_sigma_px{};
};

struct MarkerPnpOptions {
  // A marker observation is an inlier when the RMS of its four corner residuals is
  // below this (pixels). Several times the subpixel noise of ArUco corners, well
  // below the error of a flipped or misplaced marker.
  double inlier_threshold_px = 3.0;
  // At most this many markers (distinct ids first) are tried as hypotheses.
  int max_hypotheses = 200;

  void Check() const;
};

struct MarkerPnpResult {
  bool ok = false;           // false when no hypothesis had an inlier
  Rigid3d cam_from_world;    // refined on the inliers
  std::vector<bool> inlier;  // per correspondence
  int num_inliers = 0;
  double rms_px = 0.0;  // over the inliers' corners
};

// Per-marker RMS reprojection error (pixels) of `c` at `cam_from_world`; infinity when
// a corner is behind the camera.
double MarkerRmsPx(const Camera& camera, const Rigid3d& cam_from_world,
                   const MarkerCorrespondence& c);

MarkerPnpResult EstimatePoseFromMarkers(const Camera& camera,
                                        const std::vector<MarkerCorrespondence>& markers,
                                        const MarkerPnpOptions& options);

}  // namespace hoikit
