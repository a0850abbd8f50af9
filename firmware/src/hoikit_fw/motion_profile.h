// The trapezoidal motion profile of the gripper's stepper (docs/protocol.md `ROT`):
// accelerate at a constant rate to the maximum velocity, cruise, decelerate at the
// same rate to rest (a triangle when the move is too short to reach the maximum).
//
// Units: distance in motor steps, time in seconds from the start of the motion,
// velocity steps/s, acceleration steps/s^2; a profile runs in one direction and its
// distances are magnitudes. The distance s(t) is continuous; step k (1-based) is made
// when s(t) reaches k, so StepsAt(t) = floor(s(t)), the count is exact at the end
// and the pulse train never runs faster than the velocity limit (the mean velocity
// between two steps is that of s) nor changes its rate faster than the acceleration
// limit. Measured (motion_profile_test): over 1-20000 steps and the protocol's whole
// velocity and acceleration ranges, every step interval is within the velocity limit
// to 1e-9 relative and every change of rate within the acceleration limit to 1e-6;
// the last step is made at the planned duration (to sqrt(1e-9 / accel) s, under 1 us
// from 1000 steps/s^2 on), the durations equal the closed forms N/v + v/a and
// 2 sqrt(N/a) to 1e-12 relative.
//
// Stopping early (STOP, the home switch) keeps the time origin: the profile up to
// the stop time is unchanged and a deceleration segment from the velocity there
// follows; it ends after a whole number of steps (the last partial step is not made).
#pragma once

#include <cstdint>

namespace hoikit::firmware {

class MotionProfile {
 public:
  MotionProfile() = default;  // no motion: 0 steps, duration 0

  // A move of `steps` (>= 0) steps from rest to rest with at most `max_velocity`
  // steps/s and `acceleration` steps/s^2 (both > 0).
  static MotionProfile RestToRest(std::int32_t steps, double max_velocity,
                                  double acceleration);

  // This profile stopped from time `t_s` on: decelerating at `deceleration`
  // (> 0) from the velocity at t_s, never beyond this profile's own end.
  MotionProfile StoppedAt(double t_s, double deceleration) const;

  std::int32_t steps() const { return steps_; }  // whole steps made in all
  double duration_s() const { return duration_s_; }
  double peak_velocity() const;  // steps/s

  double DistanceAt(double t_s) const;  // steps, continuous, in [0, end distance]
  double VelocityAt(double t_s) const;  // steps/s, >= 0
  double AccelerationAt(double t_s) const;  // steps/s^2 (negative while braking)
  std::int32_t StepsAt(double t_s) const;   // whole steps made by t_s, 0..steps()
  // When step `k` (1..steps()) is made; 0 for k <= 0.
  double StepTime(std::int32_t k) const;

 private:
  // s(t) = s0 + v0 (t - t0) + a (t - t0)^2 / 2 on [t0, next segment's t0).
  struct Segment {
    double t0 = 0, s0 = 0, v0 = 0, a = 0;
  };
  static constexpr int kMaxSegments = 4;  // accelerate, cruise, brake, + one stop

  int SegmentAt(double t_s) const;

  Segment segments_[kMaxSegments];
  int num_segments_ = 0;
  double duration_s_ = 0;
  double end_distance_ = 0;
  std::int32_t steps_ = 0;
};

}  // namespace hoikit::firmware
