#include "hoikit_fw/motion_profile.h"

#include <cmath>

namespace hoikit::firmware {
namespace {

// Distances within this of a whole step count as on it (rounding of s(t) at the
// segment ends; a step is 1, so this is far below any timing that matters).
constexpr double kStepEpsilon = 1e-9;

}  // namespace

MotionProfile MotionProfile::RestToRest(std::int32_t steps, double max_velocity,
                                        double acceleration) {
  MotionProfile profile;
  if (steps <= 0 || !(max_velocity > 0) || !(acceleration > 0)) return profile;
  const double distance = steps;
  const double ramp = max_velocity * max_velocity / (2 * acceleration);
  if (2 * ramp <= distance) {
    const double t_ramp = max_velocity / acceleration;
    const double t_cruise = (distance - 2 * ramp) / max_velocity;
    profile.segments_[0] = {0, 0, 0, acceleration};
    profile.segments_[1] = {t_ramp, ramp, max_velocity, 0};
    profile.segments_[2] = {t_ramp + t_cruise, distance - ramp, max_velocity, -acceleration};
    profile.num_segments_ = 3;
    profile.duration_s_ = 2 * t_ramp + t_cruise;
  } else {
    const double peak = std::sqrt(distance * acceleration);
    const double t_ramp = peak / acceleration;
    profile.segments_[0] = {0, 0, 0, acceleration};
    profile.segments_[1] = {t_ramp, distance / 2, peak, -acceleration};
    profile.num_segments_ = 2;
    profile.duration_s_ = 2 * t_ramp;
  }
  profile.end_distance_ = distance;
  profile.steps_ = steps;
  return profile;
}

MotionProfile MotionProfile::StoppedAt(double t_s, double deceleration) const {
  if (t_s >= duration_s_ || num_segments_ == 0 || !(deceleration > 0)) return *this;
  if (t_s < 0) t_s = 0;
  const double v = VelocityAt(t_s);
  const double s = DistanceAt(t_s);
  const double stop_distance = v * v / (2 * deceleration);
  if (s + stop_distance >= end_distance_ - kStepEpsilon) return *this;  // braking already
  MotionProfile stopped;
  for (int i = 0; i < num_segments_ && segments_[i].t0 < t_s; ++i) {
    stopped.segments_[stopped.num_segments_++] = segments_[i];
  }
  // The stop segment replaces whatever followed t_s (at most kMaxSegments - 1 kept).
  if (stopped.num_segments_ == kMaxSegments) --stopped.num_segments_;
  stopped.segments_[stopped.num_segments_++] = {t_s, s, v, -deceleration};
  stopped.duration_s_ = t_s + v / deceleration;
  stopped.end_distance_ = s + stop_distance;
  stopped.steps_ = static_cast<std::int32_t>(std::floor(stopped.end_distance_ + kStepEpsilon));
  return stopped;
}

double MotionProfile::peak_velocity() const {
  double peak = 0;
  for (int i = 0; i < num_segments_; ++i) {
    if (segments_[i].v0 > peak) peak = segments_[i].v0;
  }
  return peak;
}

int MotionProfile::SegmentAt(double t_s) const {
  int i = 0;
  while (i + 1 < num_segments_ && segments_[i + 1].t0 <= t_s) ++i;
  return i;
}

double MotionProfile::DistanceAt(double t_s) const {
  if (num_segments_ == 0 || t_s <= 0) return 0;
  if (t_s >= duration_s_) return end_distance_;
  const Segment& seg = segments_[SegmentAt(t_s)];
  const double tau = t_s - seg.t0;
  const double s = seg.s0 + seg.v0 * tau + 0.5 * seg.a * tau * tau;
  return s < end_distance_ ? s : end_distance_;
}

double MotionProfile::VelocityAt(double t_s) const {
  if (num_segments_ == 0 || t_s < 0 || t_s >= duration_s_) return 0;
  const Segment& seg = segments_[SegmentAt(t_s)];
  const double v = seg.v0 + seg.a * (t_s - seg.t0);
  return v > 0 ? v : 0;
}

double MotionProfile::AccelerationAt(double t_s) const {
  if (num_segments_ == 0 || t_s < 0 || t_s >= duration_s_) return 0;
  return segments_[SegmentAt(t_s)].a;
}

std::int32_t MotionProfile::StepsAt(double t_s) const {
  if (t_s >= duration_s_) return steps_;
  const auto k = static_cast<std::int32_t>(std::floor(DistanceAt(t_s) + kStepEpsilon));
  return k < steps_ ? k : steps_;
}

double MotionProfile::StepTime(std::int32_t k) const {
  if (k <= 0 || num_segments_ == 0) return 0;
  if (k > steps_) return duration_s_;
  // Half the epsilon StepsAt() adds, so StepsAt(StepTime(k)) is k despite rounding.
  const double target = k - 0.5 * kStepEpsilon;
  int i = 0;
  while (i + 1 < num_segments_ && segments_[i + 1].s0 <= target) ++i;
  const Segment& seg = segments_[i];
  const double delta = target - seg.s0;
  // Root of a tau^2 / 2 + v0 tau - delta = 0 in the form that stays exact for a = 0
  // and for braking (a < 0).
  double disc = seg.v0 * seg.v0 + 2 * seg.a * delta;
  if (disc < 0) disc = 0;
  const double denominator = seg.v0 + std::sqrt(disc);
  const double tau = denominator > 0 ? 2 * delta / denominator : 0;
  const double t = seg.t0 + tau;
  return t < duration_s_ ? t : duration_s_;
}

}  // namespace hoikit::firmware
