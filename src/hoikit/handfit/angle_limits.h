// Seed 003's angle constraint (C.3, Eq. 8): a lower and upper bound for each of the 45
// joint rotation values. MANO's axis-angles are in the rest frame's axes, which differ
// between models, so hoikit bounds each joint's rotation in the joint's own anatomical
// axes, found from the model itself:
//   - distal d: from the joint to its child at rest (tips: the joint's own bone);
//   - palmar p: the direction the model's mean pose (hands_mean, a relaxed curled hand
//     in MANO and the stand-in) moves the finger's tip off d, made orthogonal to d;
//   - flexion axis f = d x p (a positive rotation about f moves d towards p), abduction
//     axis p, twist axis d.
// The value bounded is the component of the joint's axis-angle (mean included) on each
// axis. Defaults (radians; anatomical ranges of Lee and Kunii and of the hand-tracking
// literature, widened a little so that the limits only stop impossible poses):
//   finger MCP flexion [-0.5, 1.75], abduction +-0.5, twist +-0.3
//   finger PIP flexion [-0.15, 2.0], abduction +-0.2, twist +-0.2
//   finger DIP flexion [-0.3, 1.6],  abduction +-0.2, twist +-0.2
//   thumb CMC flexion [-0.8, 1.2], abduction +-0.9, twist +-0.7
//   thumb MCP flexion [-0.4, 1.2], abduction +-0.4, twist +-0.4
//   thumb IP flexion [-0.4, 1.5],  abduction +-0.25, twist +-0.25
#pragma once

#include <Eigen/Core>
#include <array>

#include "hoikit/hand/mesh_model.h"

namespace hoikit {

struct JointLimits {
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // rows: flexion, abduction, twist
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(-3.2);  // radians
  Eigen::Vector3d upper = Eigen::Vector3d::Constant(3.2);   // radians
};

// Joints 1..15 (index 0 = MANO joint 1).
using AngleLimits = std::array<JointLimits, kMeshJoints - 1>;

// The default limits above in `model`'s axes (found from its rest joints and mean).
AngleLimits DefaultAngleLimits(const HandMeshModel& model);

// Eq. 8 for one joint: the sum of the hinges max(lower - a, 0) + max(a - upper, 0) of
// its three components a = axes * angle_axis, radians.
double AngleLimitExcess(const JointLimits& limits, const Eigen::Vector3d& angle_axis);

}  // namespace hoikit
