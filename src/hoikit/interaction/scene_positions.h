// Where the hand and an object are in the camera frame (metres), for the handover
// state's distances and the offer's zone and stillness: from the aligned depth image
// when there is one, else from the known sizes (a monocular range, coarse: it
// ignores foreshortening).
//
//   palm centre   the median depth at the confident palm keypoints (wrist and the four
//                 MCPs, 3×3 window) plus palm_depth_offset_m (the palm centre of the
//                 21-keypoint hand, joint centres, lies behind the visible skin), on
//                 the ray through their mean pixel; without depth, at the range where
//                 the wrist–middle-MCP length in pixels is palm_length_m;
//   object centre the median depth of the object's own pixels (its box without the
//                 hand's pixels, box_depth.h) plus half its mean horizontal extent, on
//                 the ray through the box centre; without depth, or with too few of its
//                 own pixels (the hand hides it), at the range where its mean extent
//                 spans the box's mean side. The keypoint pose's translation,
//                 when there is one, is better than either (the caller prefers it).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "hoikit/camera/camera.h"
#include "hoikit/interaction/box_depth.h"
#include "hoikit/interaction/observations.h"

namespace hoikit {

struct ScenePositionOptions {
  double min_keypoint_score = 0.5;
  double palm_depth_offset_m = 0.01;
  double palm_length_m = 0.088;  // wrist to middle MCP of the average adult hand
  BoxDepthOptions depth;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

// `from_depth`, when given, says whether the depth image gave the depth.
std::optional<Eigen::Vector3d> PalmInCam(const Camera& camera, const HandObservation& hand,
                                         const DepthImage* depth,
                                         const ScenePositionOptions& options,
                                         bool* from_depth = nullptr);

// `size_m`: the object's box extents (x, y, z, metres), when its class is known;
// `hand_pixels`: the pixels of the hand that may cover it (hand_mask.h, box_depth.h).
std::optional<Eigen::Vector3d> ObjectCentreInCam(const Camera& camera,
                                                 const ObjectObservation& object,
                                                 const Eigen::Vector3d* size_m,
                                                 const DepthImage* depth,
                                                 const DepthSelection& hand_pixels,
                                                 const ScenePositionOptions& options,
                                                 bool* from_depth = nullptr);

}  // namespace hoikit
