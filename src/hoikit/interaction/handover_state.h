// The handover states of seed 002's human-to-robot handover and the rules between
// them, on per-frame predicates (handover_tracker.h measures and filters them):
//
//   idle      no hand, or no object within reach of the hand
//   approach  the hand is within approach distance of an object, not holding one
//   grasp     the proximity gate is on: the hand is at (reaching, closing on, holding,
//             carrying) an object
//   offer     the held object is held still inside the handover zone
//   transfer  ... and the robot's gripper reaches it (gripper pose or contact signal)
//   released  after a transfer, the hand has let go; until it has withdrawn
//
//   from             to                 when
//   idle             grasp / approach   holding / near
//   approach         grasp / idle       holding / away
//   grasp            offer              offered
//   grasp, offer     approach / idle    not holding (let go without a transfer), near / not
//   offer            transfer           engaged
//   offer            grasp              not offered (moved, or out of the zone)
//   transfer         released           not holding
//   released         grasp / idle       holding (taken back) / away
//
// "near" and "away" are two distances (approach < leave), so a hand hovering at the
// boundary does not chatter.
#pragma once

#include <Eigen/Core>
#include <string_view>

namespace hoikit {

enum class HandoverState { kIdle, kApproach, kGrasp, kOffer, kTransfer, kReleased };
inline constexpr int kNumHandoverStates = 6;

std::string_view HandoverStateName(HandoverState state);  // "idle", "approach", ...
// False when `name` is none of the names.
bool ParseHandoverState(std::string_view name, HandoverState* state);

struct HandoverPredicates {
  bool hand = false;      // a hand is in view
  bool holding = false;   // the proximity gate is on
  bool near = false;      // the hand is within the approach distance of an object
  bool away = false;      // no hand, or the hand is beyond the leave distance of all
  bool offered = false;   // the held object is still inside the handover zone
  bool engaged = false;   // the gripper reaches or touches the held object
};

// The state after `state` given this frame's predicates (the rules above).
HandoverState NextHandoverState(HandoverState state, const HandoverPredicates& p);

// An axis-aligned box in the camera frame (metres) where the human offers the object.
struct HandoverZone {
  Eigen::Vector3d min_m = Eigen::Vector3d(-0.15, -0.15, 0.35);
  Eigen::Vector3d max_m = Eigen::Vector3d(0.15, 0.10, 0.70);
  // Inside the box grown by `margin_m` on every side.
  bool Contains(const Eigen::Vector3d& point_in_cam, double margin_m = 0.0) const;
};

}  // namespace hoikit
