// Two hands moving as in grasping and tool use: each wrist follows a smooth random
// path (a sum of sinusoids per axis, scaled to the requested mean speed), the hand
// turns slowly about a palm-down base orientation, and the fingers close and open
// (blending the open and fist presets of hand/hand_model.h). MeshHandTrajectory moves
// a hand mesh model (hand/mesh_model.h: MANO or the stand-in) along the same kind of
// path: a random subject shape, the first PCA synergy closing and opening the hand and
// the next three varying slowly, and its keypoints from the model.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "hoikit/hand/hand_model.h"
#include "hoikit/hand/mesh_skinning.h"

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
  // Mesh hands only: betas drawn N(0, shape_sigma^2); the first PCA coefficient moves
  // between close_min (open) and close_max (closed).
  double shape_sigma = 0.7;
  double close_min = -0.3, close_max = 3.0;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

// The 21 keypoints (rig frame, metres) at each of `times` (seconds). Checks `options`.
std::vector<std::array<Eigen::Vector3d, kNumHandKeypoints>> HandTrajectory(
    const HandMotionOptions& options, const std::vector<double>& times);

struct MeshHandMotion {
  Eigen::VectorXd shape;                       // the subject's betas
  std::vector<HandMeshParameters> parameters;  // per time: 45 axis-angles (HandPoseSpace{})
  // Per time: the coefficient of the first PCA component (the closing synergy) in
  // parameters' hand_pose, between close_min and close_max.
  std::vector<double> closure;
  std::vector<std::array<Eigen::Vector3d, kNumHandKeypoints>> keypoints;  // rig frame
};

// `model` driven along a path like HandTrajectory's (its own random draws), the palm
// centre following the path. The base orientation assumes the model's frame is
// hoikit's hand frame (the stand-in's; MANO's rest frame differs, so a MANO hand moves
// just as smoothly, turned). Checks `options`.
MeshHandMotion MeshHandTrajectory(const HandMotionOptions& options,
                                  const HandMeshModel& model,
                                  const std::vector<double>& times);

}  // namespace hoikit
