#include "hoikit/interaction/handover_tracker.h"

#include "hoikit/core/check.h"

namespace hoikit {

void HandoverOptions::Check() const {
  HOIKIT_CHECK_OPTION(HandoverOptions, approach_distance_m, approach_distance_m > 0.0);
  HOIKIT_CHECK_OPTION(HandoverOptions, leave_distance_m,
                      leave_distance_m >= approach_distance_m);
  const bool zone_ordered = (zone.max_m.array() > zone.min_m.array()).all();
  HOIKIT_CHECK_OPTION(HandoverOptions, zone_ordered, zone_ordered);
  HOIKIT_CHECK_OPTION(HandoverOptions, zone_margin_m, zone_margin_m >= 0.0);
  HOIKIT_CHECK_OPTION(HandoverOptions, still_speed_mps, still_speed_mps > 0.0);
  HOIKIT_CHECK_OPTION(HandoverOptions, moving_speed_mps,
                      moving_speed_mps >= still_speed_mps);
  HOIKIT_CHECK_OPTION(HandoverOptions, still_window_s, still_window_s > 0.0);
  HOIKIT_CHECK_OPTION(HandoverOptions, gripper_reach_m, gripper_reach_m > 0.0);
  HOIKIT_CHECK_OPTION(HandoverOptions, hold_frames, hold_frames >= 0);
}

namespace {

// Keeps the last measured value for `hold_frames` frames without a measurement.
template <typename T>
void Hold(std::optional<T>& value, int& age, const std::optional<T>& measured,
          int hold_frames) {
  if (measured) {
    value = measured;
    age = 0;
  } else if (value && ++age > hold_frames) {
    value.reset();
  }
}

}  // namespace

HandoverTracker::HandoverTracker(const HandoverOptions& options)
    : options_(options), motion_(options.still_window_s) {
  options_.Check();
}

HandoverStep HandoverTracker::Update(std::int64_t frame, double t,
                                     const HandoverMeasurements& m) {
  if (!started_) {
    state_since_ = t;
    started_ = true;
  }
  HandoverStep step;
  const int hold = options_.hold_frames;
  hand_age_ = m.hand ? 0 : hand_age_ + 1;
  const bool hand = hand_age_ <= hold;
  Hold(distance_, distance_age_, m.hand_object_distance_m, hold);
  Hold(gripper_, gripper_age_, m.gripper_in_cam, hold);
  Hold(contact_, contact_age_, m.contact, hold);

  // Gate events, and the held object's motion (restarted with every new hold).
  const bool holding = m.gate == GateDecision::kHandObject;
  if (holding != gate_on_ || (holding && m.gated_track != gate_track_)) {
    if (gate_on_) step.events.push_back({frame, t, "gate_off", {}, {}, 0.0, gate_track_});
    if (holding) step.events.push_back({frame, t, "gate_on", {}, {}, 0.0, m.gated_track});
    gate_on_ = holding;
    gate_track_ = holding ? m.gated_track : -1;
    motion_.Clear();
    held_.reset();
    in_zone_ = still_ = false;
  }
  if (holding) {
    Hold(held_, held_age_, m.held_object_in_cam, hold);
    if (m.held_object_in_cam) motion_.Add(t, *m.held_object_in_cam);
  }
  step.object_speed_mps = holding ? motion_.Speed() : std::nullopt;
  if (held_) {
    in_zone_ = options_.zone.Contains(*held_, in_zone_ ? options_.zone_margin_m : 0.0);
  } else {
    in_zone_ = false;
  }
  if (step.object_speed_mps) {
    still_ = still_ ? *step.object_speed_mps <= options_.moving_speed_mps
                    : *step.object_speed_mps < options_.still_speed_mps;
  } else {
    still_ = false;
  }
  if (contact_) {
    engaged_ = *contact_;
  } else if (gripper_ && held_) {
    engaged_ = (*gripper_ - *held_).norm() < options_.gripper_reach_m;
  } else {
    engaged_ = false;
  }

  HandoverPredicates& p = step.predicates;
  p.hand = hand;
  p.holding = holding;
  p.near = hand && distance_ && *distance_ < options_.approach_distance_m;
  p.away = !hand || (distance_ && *distance_ > options_.leave_distance_m);
  p.offered = holding && in_zone_ && still_;
  p.engaged = holding && engaged_;

  const HandoverState next = NextHandoverState(state_, p);
  if (next != state_) {
    step.events.push_back({frame, t, "state", state_, next, t - state_since_, -1});
    state_ = next;
    state_since_ = t;
  }
  step.state = state_;
  step.state_duration_s = t - state_since_;
  return step;
}

}  // namespace hoikit
