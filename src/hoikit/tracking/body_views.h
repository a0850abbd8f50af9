// From a step's marker detections to the BodyView lists EstimateBodyPose takes: the
// detections are split by body with the marker maps (object, each fingertip part),
// and each camera's chain cam_from_ref is set for the body's reference frame.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hoikit/markers/marker_detection.h"
#include "hoikit/camera/rig.h"
#include "hoikit/markers/marker_map.h"
#include "hoikit/tracking/body_pose.h"

namespace hoikit {

// What the cameras saw at one step: per rig camera (rig order) its detections, or
// nullopt when the camera has no image for the step.
struct StepDetections {
  int step = 0;
  std::vector<std::optional<std::vector<MarkerDetection>>> cameras;
};

// One view per rig camera that has an image: the detections whose id belongs to `map`
// (corners in the body frame), with cam_from_ref = cam_from_box * box_from_ref.
std::vector<BodyView> MakeBodyViews(const Rig& rig, const StepDetections& detections,
                                    const MarkerMap& map, const Rigid3d& box_from_ref);

// Detections whose id is in none of `maps`, over all cameras of the step.
int CountUnmatchedDetections(const StepDetections& detections,
                             const std::vector<const MarkerMap*>& maps);

}  // namespace hoikit
