// Re-identification of marker detections at a known body pose. ArUco misreads an id
// now and then (a wrong bit, a neighbouring dictionary word) while its corners are
// still the corners of a real marker; such a detection is an outlier under its read
// id but fits the projection of the marker it really is. Given the body's pose, every
// detection of a camera is matched to the projected marker (and corner order) whose
// four corners it fits best; matches within `max_rms_px` become the body's
// observations, under the map's id.
#pragma once

#include <vector>

#include "hoikit/camera/rig.h"
#include "hoikit/markers/marker_map.h"
#include "hoikit/tracking/body_pose.h"
#include "hoikit/tracking/body_views.h"

namespace hoikit {

struct ReidentifyResult {
  std::vector<BodyView> views;  // as MakeBodyViews, ids as matched
  int reidentified = 0;         // detections whose read id differed from the match
};

// Each map marker is claimed by at most one detection per camera (the closest).
ReidentifyResult ReidentifyMarkers(const Rig& rig, const StepDetections& detections,
                                   const MarkerMap& map, const Rigid3d& box_from_ref,
                                   const Rigid3d& ref_from_body, double max_rms_px);

}  // namespace hoikit
