// What the handover perception sees in one colour frame: hand detections (box, side,
// 21 keypoints in the order of DESIGN.md "Hand keypoints") and object detections
// (box, class, score, optional track id from the detector), and the aligned depth
// image when there is one. The object's 9 keypoints are not here: they come from the
// keypoint network, which the proximity gate decides whether to run.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hoikit/hand/keypoints.h"
#include "hoikit/interaction/depth_image.h"
#include "hoikit/interaction/pixel_box.h"

namespace hoikit {

struct HandObservation {
  HandSide side = HandSide::kRight;
  double score = 0.0;  // hand-level confidence in [0, 1]
  PixelBox box;
  std::array<Keypoint2D, kNumHandKeypoints> keypoints;  // score 0: not detected
};

struct ObjectObservation {
  std::string class_name;  // the detector's label ("cup", "bottle", ...)
  double score = 0.0;      // in [0, 1]
  PixelBox box;
  int track = -1;  // the detector's track id; -1: none (object_tracks.h assigns one)
};

struct InteractionFrame {
  std::int64_t frame = 0;
  double t = 0.0;  // seconds
  std::vector<HandObservation> hands;
  std::vector<ObjectObservation> objects;
  const DepthImage* depth = nullptr;  // aligned depth; null when the frame has none
};

}  // namespace hoikit
