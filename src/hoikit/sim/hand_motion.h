// Two hands moving as in grasping and tool use: each wrist follows a smooth random
// path (a sum of sinusoids per axis, scaled to the requested mean speed), the hand
// turns slowly about a palm-down base orientation, and the fingers close and open
// (blending the open and fist presets of hand/hand_model.h).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "hoikit/hand/hand_model.h"

namespace hoikit {

struct HandMotionOptions {
  std::uint64_t seed = 1;
  double wrist_speed = 0.15;  // mean speed of the palm centre, m/s
  // Centre of each hand's workspace (rig frame, metres) and the direction the fingers
  // point at rest (unit, horizontal).
  Eigen::Vector3d centre = Eigen::Vector3d(0.12, 0.0, 0.15);
  Eigen::Vector3d forward = Eigen::Vector3d(-1.0, 0.0, 0.0);
  double extent = 0.08;  // typical excursion from the centre, metres
  HandSide side = HandSide::kRight;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

// The 21 keypoints (rig frame, metres) at each of `times` (seconds). Checks `options`.
std::vector<std::array<Eigen::Vector3d, kNumHandKeypoints>> HandTrajectory(
    const HandMotionOptions& options, const std::vector<double>& times);

}  // namespace hoikit
