#include "hoikit/interaction/handover_tracker.h"

#include <gtest/gtest.h>

#include <vector>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

constexpr double kDt = 1.0 / 30.0;

struct Script {
  std::vector<HandoverMeasurements> frames;
  void Add(int n, const HandoverMeasurements& m) { frames.insert(frames.end(), n, m); }
};

HandoverMeasurements Hand(double distance) {
  HandoverMeasurements m;
  m.hand = true;
  m.gate = GateDecision::kHandOnly;
  m.hand_object_distance_m = distance;
  return m;
}

HandoverMeasurements Holding(const Eigen::Vector3d& object) {
  HandoverMeasurements m = Hand(0.05);
  m.gate = GateDecision::kHandObject;
  m.gated_track = 3;
  m.held_object_in_cam = object;
  return m;
}

std::vector<HandoverState> RunScript(const Script& script, const HandoverOptions& options,
                               std::vector<HandoverEvent>* events = nullptr) {
  HandoverTracker tracker(options);
  std::vector<HandoverState> states;
  for (std::size_t f = 0; f < script.frames.size(); ++f) {
    const HandoverStep step = tracker.Update(static_cast<std::int64_t>(f), f * kDt,
                                             script.frames[f]);
    states.push_back(step.state);
    if (events) events->insert(events->end(), step.events.begin(), step.events.end());
  }
  return states;
}

TEST(HandoverTracker, AFullHandoverWithEventsAndTimes) {
  HandoverOptions options;
  const Eigen::Vector3d in_zone(0.0, 0.0, 0.5), outside(0.3, 0.2, 0.5);
  Script s;
  s.Add(10, Hand(0.5));           // 0-9 idle
  s.Add(10, Hand(0.2));           // 10-19 approach
  s.Add(10, Holding(outside));    // 20-29 grasp, outside the zone
  s.Add(20, Holding(in_zone));    // 30-49 still in the zone: offer once the window fills
  HandoverMeasurements engaged = Holding(in_zone);
  engaged.contact = true;
  s.Add(10, engaged);             // 50-59 transfer
  s.Add(10, Hand(0.1));           // 60-69 released
  s.Add(10, Hand(0.5));           // 70-79 idle
  std::vector<HandoverEvent> events;
  const std::vector<HandoverState> states = RunScript(s, options, &events);
  using S = HandoverState;
  EXPECT_EQ(states[9], S::kIdle);
  EXPECT_EQ(states[10], S::kApproach);
  EXPECT_EQ(states[20], S::kGrasp);
  EXPECT_EQ(states[30], S::kGrasp);
  // The window (0.3 s, 10 frames at 30 fps) needs 80 % of its span: 8 frames of the
  // still object (frames 30-38) before its speed is known.
  int first_offer = -1;
  for (int f = 30; f < 50; ++f) {
    if (states[f] == S::kOffer && first_offer < 0) first_offer = f;
  }
  EXPECT_GE(first_offer, 37);
  EXPECT_LE(first_offer, 40);
  EXPECT_EQ(states[49], S::kOffer);
  EXPECT_EQ(states[50], S::kTransfer);
  EXPECT_EQ(states[60], S::kReleased);
  EXPECT_EQ(states[70], S::kIdle);
  int state_events = 0, gate_on = 0, gate_off = 0;
  for (const HandoverEvent& e : events) {
    if (e.kind == "state") ++state_events;
    if (e.kind == "gate_on") ++gate_on;
    if (e.kind == "gate_off") ++gate_off;
  }
  EXPECT_EQ(state_events, 6);
  EXPECT_EQ(gate_on, 1);
  EXPECT_EQ(gate_off, 1);
  EXPECT_EQ(events[0].kind, "state");
  EXPECT_EQ(events[0].from, S::kIdle);
  EXPECT_EQ(events[0].to, S::kApproach);
  EXPECT_NEAR(events[0].duration_s, 10 * kDt, 1e-12);
}

TEST(HandoverTracker, MissedMeasurementsAreHeldForHoldFrames) {
  HandoverOptions options;
  Script s;
  s.Add(5, Hand(0.2));
  HandoverMeasurements lost;  // no hand detected, no distance
  s.Add(3, lost);
  s.Add(5, Hand(0.2));
  s.Add(options.hold_frames + 1, lost);
  const std::vector<HandoverState> states = RunScript(s, options);
  for (int f = 0; f < 13; ++f) EXPECT_EQ(states[f], HandoverState::kApproach) << f;
  EXPECT_EQ(states.back(), HandoverState::kIdle);
}

TEST(HandoverTracker, WithoutHysteresisTheFilterIsTheIdentity) {
  HandoverOptions options;
  options.hold_frames = 0;
  Script s;
  s.Add(5, Hand(0.2));
  s.Add(1, HandoverMeasurements{});
  s.Add(5, Hand(0.2));
  const std::vector<HandoverState> states = RunScript(s, options);
  EXPECT_EQ(states[4], HandoverState::kApproach);
  EXPECT_EQ(states[5], HandoverState::kIdle);
  EXPECT_EQ(states[6], HandoverState::kApproach);
}

TEST(HandoverTracker, TheGripperPoseEngagesWithinReach) {
  HandoverOptions options;
  const Eigen::Vector3d in_zone(0.0, 0.0, 0.5);
  Script s;
  s.Add(15, Holding(in_zone));
  HandoverMeasurements far = Holding(in_zone), close = Holding(in_zone);
  far.gripper_in_cam = in_zone + Eigen::Vector3d(0.2, 0.0, 0.0);
  close.gripper_in_cam = in_zone + Eigen::Vector3d(0.03, 0.0, 0.0);
  s.Add(3, far);
  s.Add(3, close);
  const std::vector<HandoverState> states = RunScript(s, options);
  EXPECT_EQ(states[17], HandoverState::kOffer);
  EXPECT_EQ(states[18], HandoverState::kTransfer);
}

TEST(MotionWindow, ConstantVelocityGivesItsSpeed) {
  MotionWindow window(0.3);
  EXPECT_FALSE(window.Speed().has_value());
  for (int f = 0; f < 30; ++f) {
    window.Add(f * kDt, Eigen::Vector3d(0.1 * f * kDt, 0.0, 0.5));
  }
  ASSERT_TRUE(window.Speed().has_value());
  EXPECT_NEAR(*window.Speed(), 0.1, 1e-12);
}

TEST(HandoverOptions, CheckNamesTheField) {
  HandoverOptions options;
  options.leave_distance_m = 0.1;
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace hoikit
