// The handover state over a stream of frames (handover_state.h): per frame the
// measurements (gate decision, hand-to-object distance, the held object's position,
// the gripper's position or contact signal) become the predicates, filtered against
// noise, and the rules give the state; every change is an event with its time and
// the time spent in the state left.
//
// Filtering (hysteresis):
//   near / away   distance below approach_distance_m / above leave_distance_m;
//   offered       the held object inside the zone (leaving it only beyond
//                 zone_margin_m) and still: its speed over still_window_s
//                 (motion_window.h) below still_speed_mps, moving again only above
//                 moving_speed_mps;
//   engaged       the contact signal when the stream has one, else the gripper
//                 within gripper_reach_m of the held object;
//   a missing measurement (no hand detected, no depth this frame, no gripper
//   message) keeps its last value for hold_frames frames.
// With zone_margin_m = 0, moving_speed_mps = still_speed_mps and hold_frames = 0 the
// filter is the identity: that is how the simulator labels its true states.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/interaction/handover_state.h"
#include "hoikit/interaction/motion_window.h"
#include "hoikit/interaction/proximity_gate.h"

namespace hoikit {

struct HandoverOptions {
  double approach_distance_m = 0.30;  // palm centre to object centre: near below
  double leave_distance_m = 0.35;     // away above (> approach_distance_m)
  HandoverZone zone;                  // camera frame, metres
  double zone_margin_m = 0.02;        // hysteresis on leaving the zone
  double still_speed_mps = 0.05;      // still below (m/s)
  double moving_speed_mps = 0.08;     // moving again above (m/s, >= still_speed_mps)
  double still_window_s = 0.3;
  double gripper_reach_m = 0.06;      // gripper to the held object's centre
  int hold_frames = 5;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct HandoverMeasurements {
  bool hand = false;  // a hand detected in this frame
  GateDecision gate = GateDecision::kNoHand;
  int gated_track = -1;
  // Palm centre to the nearest object's centre, metres (nullopt: not measurable).
  std::optional<double> hand_object_distance_m;
  // The gated object's centre in the camera frame, metres.
  std::optional<Eigen::Vector3d> held_object_in_cam;
  std::optional<Eigen::Vector3d> gripper_in_cam;  // metres, camera frame
  std::optional<bool> contact;                    // the gripper's contact signal
};

struct HandoverEvent {
  std::int64_t frame = 0;
  double t = 0.0;  // seconds
  std::string kind;  // "state", "gate_on", "gate_off"
  HandoverState from = HandoverState::kIdle;  // "state" only
  HandoverState to = HandoverState::kIdle;
  double duration_s = 0.0;  // "state": time spent in `from`
  int track = -1;           // gate events: the object's track
};

struct HandoverStep {
  HandoverState state = HandoverState::kIdle;
  HandoverPredicates predicates;
  std::optional<double> object_speed_mps;  // the held object's windowed speed
  double state_duration_s = 0.0;           // time in `state` so far
  std::vector<HandoverEvent> events;
};

class HandoverTracker {
 public:
  explicit HandoverTracker(const HandoverOptions& options = {});
  HandoverStep Update(std::int64_t frame, double t, const HandoverMeasurements& m);
  HandoverState state() const { return state_; }

 private:
  HandoverOptions options_;
  HandoverState state_ = HandoverState::kIdle;
  double state_since_ = 0.0;
  bool started_ = false;
  int hand_age_ = 1 << 20;  // frames since a hand was last detected
  MotionWindow motion_;
  int motion_track_ = -1;
  bool in_zone_ = false, still_ = false, engaged_ = false, gate_on_ = false;
  int gate_track_ = -1;
  std::optional<double> distance_;
  int distance_age_ = 0;
  std::optional<Eigen::Vector3d> held_;
  int held_age_ = 0;
  std::optional<Eigen::Vector3d> gripper_;
  int gripper_age_ = 0;
  std::optional<bool> contact_;
  int contact_age_ = 0;
};

}  // namespace hoikit
