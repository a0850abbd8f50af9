#include "hoikit/handfit/angle_limits.h"

#include <Eigen/Geometry>

#include "hoikit/hand/mesh_skinning.h"

namespace hoikit {
namespace {

// MANO joint order: 1-3 index, 4-6 middle, 7-9 pinky, 10-12 ring, 13-15 thumb.
bool IsThumb(int joint) { return joint >= 13; }
int Level(int joint) { return (joint - 1) % 3; }  // 0 MCP/CMC, 1 PIP/MCP, 2 DIP/IP

JointLimits Bounds(int joint) {
  struct Range {
    double flex_lo, flex_hi, abduction, twist;
  };
  static constexpr Range kFinger[3] = {
      {-0.5, 1.75, 0.5, 0.3}, {-0.15, 2.0, 0.2, 0.2}, {-0.3, 1.6, 0.2, 0.2}};
  static constexpr Range kThumb[3] = {
      {-0.8, 1.2, 0.9, 0.7}, {-0.4, 1.2, 0.4, 0.4}, {-0.4, 1.5, 0.25, 0.25}};
  const Range& r = IsThumb(joint) ? kThumb[Level(joint)] : kFinger[Level(joint)];
  JointLimits limits;
  limits.lower = Eigen::Vector3d(r.flex_lo, -r.abduction, -r.twist);
  limits.upper = Eigen::Vector3d(r.flex_hi, r.abduction, r.twist);
  return limits;
}

}  // namespace

AngleLimits DefaultAngleLimits(const HandMeshModel& model) {
  // Rest joints and tips (flat pose), and the tips at the mean pose.
  HandMeshParameters flat;
  HandPoseSpace flat_space;
  flat_space.flat_hand_mean = true;
  const PosedHandMesh rest = PoseHandMesh(model, flat_space, flat);
  const PosedHandMesh mean = PoseHandMesh(model, HandPoseSpace{}, flat);
  const auto& parents = model.arrays().parents;
  AngleLimits limits;
  for (int j = 1; j < kMeshJoints; ++j) {
    // The finger's tip keypoint: MANO-21 index 16 + finger (thumb, index, middle,
    // ring, pinky); joints 1-3 index, 4-6 middle, 7-9 pinky, 10-12 ring, 13-15 thumb.
    static constexpr int kFingerOfJoint[kMeshJoints] = {0, 1, 1, 1, 2, 2, 2, 4,
                                                        4, 4, 3, 3, 3, 0, 0, 0};
    const int tip_keypoint = kKeypointOfMano21[16 + kFingerOfJoint[j]];
    const bool last = Level(j) == 2;
    const Eigen::Vector3d child =
        last ? rest.keypoints[tip_keypoint] : rest.joints[j + 1];
    Eigen::Vector3d distal = (child - rest.joints[j]).normalized();
    if (!distal.allFinite()) distal = (rest.joints[j] - rest.joints[parents[j]]).normalized();
    Eigen::Vector3d palmar = mean.keypoints[tip_keypoint] - rest.keypoints[tip_keypoint];
    palmar -= palmar.dot(distal) * distal;
    if (palmar.norm() < 1e-9) palmar = distal.unitOrthogonal();
    palmar.normalize();
    JointLimits joint = Bounds(j);
    joint.axes.row(0) = distal.cross(palmar).transpose();
    joint.axes.row(1) = palmar.transpose();
    joint.axes.row(2) = distal.transpose();
    limits[j - 1] = joint;
  }
  return limits;
}

double AngleLimitExcess(const JointLimits& limits, const Eigen::Vector3d& angle_axis) {
  const Eigen::Vector3d a = limits.axes * angle_axis;
  return (limits.lower - a).cwiseMax(0.0).sum() + (a - limits.upper).cwiseMax(0.0).sum();
}

}  // namespace hoikit
