// Which of a body's marker observations the pose refinement uses (body_pose.h steps 2-4):
// markers that agree with a candidate pose, then, at each refined pose, markers with
// at least two close corners, the obliquity rule, and corners within a robust number
// of sigmas. Also the per-corner quantities those rules and the refinement share.
#pragma once

#include <array>
#include <vector>

#include "hoikit/geometry/rigid3.h"
#include "hoikit/markers/marker_pnp.h"
#include "hoikit/tracking/body_pose.h"

namespace hoikit {

// Markers and corners used, indexed [view][marker] and [view][marker][corner].
struct BodyPoseSelection {
  std::vector<std::vector<bool>> marker;
  std::vector<std::vector<std::array<bool, 4>>> corner;
  int markers = 0;  // markers used
  int oblique = 0;  // markers left out by the obliquity rule

  bool operator==(const BodyPoseSelection& o) const {
    return marker == o.marker && corner == o.corner;
  }
};

// RMS pixel error of the marker's four corners with the body at ref_from_body.
double MarkerRmsAtPose(const BodyView& view, const Rigid3d& ref_from_body,
                       const MarkerCorrespondence& c);

// The corner's 1-sigma noise per image coordinate, pixels (BodyPoseOptions).
double CornerSigmaPx(const MarkerCorrespondence& c, int k, const BodyPoseOptions& options);

// Pixel error of corner k at cam_from_body; infinity when behind the camera.
double CornerErrorPx(const BodyView& view, const Rigid3d& cam_from_body,
                     const MarkerCorrespondence& c, int k);

// Markers whose corner RMS is below `threshold_px` at the pose, all their corners.
BodyPoseSelection SelectAgreeingMarkers(const std::vector<BodyView>& views,
                                        const Rigid3d& ref_from_body, double threshold_px);

// Re-classifies every observation at a refined pose (BodyPoseOptions: outlier_px,
// max_obliquity_deg, outlier_sigmas).
BodyPoseSelection ReselectObservations(const std::vector<BodyView>& views,
                                       const Rigid3d& ref_from_body,
                                       const BodyPoseOptions& options);

}  // namespace hoikit
