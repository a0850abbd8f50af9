// In-memory form of the keypoint JSON lines of DESIGN.md "Keypoints": one frame of one
// camera, with the detected hands' 2D keypoints (pixels, OpenCV convention) and
// per-keypoint scores, and optionally MediaPipe-style world landmarks (metres, origin
// near the hand's centre, axes parallel to the camera's).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/hand/skeleton.h"

namespace hoikit {

struct Keypoint2D {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  double score = 0.0;  // detector confidence in [0, 1]; 0 = not detected
};

struct HandDetection {
  HandSide side = HandSide::kRight;
  double score = 0.0;  // hand-level confidence in [0, 1]
  std::array<Keypoint2D, kNumHandKeypoints> keypoints;
  // MediaPipe-style world landmarks, metres, hand-centred, camera-aligned axes.
  std::optional<std::array<Eigen::Vector3d, kNumHandKeypoints>> world;
};

struct KeypointFrame {
  std::int64_t frame = 0;
  std::string camera;
  double t = 0.0;  // seconds
  std::string image;  // the still image the frame was detected in; empty for a stream
  std::vector<HandDetection> hands;
};

}  // namespace hoikit
