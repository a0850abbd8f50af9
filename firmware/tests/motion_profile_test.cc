// The trapezoidal planner against its closed forms and its limits, checked on the
// step pulse train itself: between any two steps the mean velocity is at most the
// maximum, and the change of mean velocity between consecutive step intervals is at
// most the acceleration times the time between the intervals' centres (the bound
// that holds for any velocity curve with |dv/dt| <= accel).
#include "hoikit_fw/motion_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace hoikit::firmware {
namespace {

constexpr double kRelative = 1e-9;

double ClosedFormDuration(int steps, double v, double a) {
  if (steps >= v * v / a) return steps / v + v / a;
  return 2 * std::sqrt(steps / a);
}

// Checks every step of `profile` against `vmax` and `accel`.
void ExpectWithinLimits(const MotionProfile& profile, double vmax, double accel) {
  const int n = profile.steps();
  std::vector<double> times(n + 1, 0.0);
  for (int k = 1; k <= n; ++k) {
    times[k] = profile.StepTime(k);
    ASSERT_GE(times[k], times[k - 1]) << "step " << k;
    ASSERT_EQ(profile.StepsAt(times[k]), k) << "step " << k;
    if (k > 1) {
      ASSERT_EQ(profile.StepsAt(0.5 * (times[k - 1] + times[k])), k - 1) << "step " << k;
    }
  }
  double last_velocity = 0, last_centre = 0;
  for (int k = 1; k <= n; ++k) {
    const double interval = times[k] - times[k - 1];
    ASSERT_GT(interval, 0) << "step " << k;
    const double velocity = 1.0 / interval;
    ASSERT_LE(velocity, vmax * (1 + kRelative)) << "step " << k;
    const double centre = 0.5 * (times[k] + times[k - 1]);
    if (k > 1) {
      const double change = std::fabs(velocity - last_velocity);
      ASSERT_LE(change, accel * (centre - last_centre) * (1 + 1e-6) + 1e-9)
          << "steps " << k - 1 << "-" << k;
    }
    last_velocity = velocity;
    last_centre = centre;
  }
  // The continuous curve too, sampled.
  for (int i = 0; i <= 2000; ++i) {
    const double t = profile.duration_s() * i / 2000.0;
    ASSERT_LE(profile.VelocityAt(t), vmax * (1 + kRelative));
    ASSERT_LE(std::fabs(profile.AccelerationAt(t)), accel * (1 + kRelative));
  }
  EXPECT_EQ(profile.StepsAt(profile.duration_s()), n);
  EXPECT_LE(times[n], profile.duration_s());
}

TEST(MotionProfile, MatchesTheClosedFormAndStaysWithinLimitsOnAGrid) {
  for (int steps : {1, 2, 3, 10, 59, 60, 61, 160, 1000, 3200, 20000}) {
    for (double vmax : {1.0, 37.5, 300.0, 500.0}) {
      for (double accel : {1.0, 100.0, 1500.0, 5000.0}) {
        SCOPED_TRACE(::testing::Message() << steps << " steps, vmax " << vmax
                                          << ", accel " << accel);
        const MotionProfile profile = MotionProfile::RestToRest(steps, vmax, accel);
        EXPECT_EQ(profile.steps(), steps);
        EXPECT_NEAR(profile.duration_s(), ClosedFormDuration(steps, vmax, accel),
                    1e-12 * profile.duration_s());
        EXPECT_LE(profile.peak_velocity(), vmax * (1 + kRelative));
        ExpectWithinLimits(profile, vmax, accel);
        // The last step ends the motion: s reaches N - epsilon/2 a moment before T.
        EXPECT_LE(profile.duration_s() - profile.StepTime(steps),
                  std::sqrt(1e-9 / accel) * 1.01 + 1e-12);
      }
    }
  }
}

TEST(MotionProfile, TheProtocolExample) {
  // docs/protocol.md: ROT 160 300 1500 -> 733 ms (0.2 s ramps, 100 steps cruising).
  const MotionProfile profile = MotionProfile::RestToRest(160, 300, 1500);
  EXPECT_NEAR(profile.duration_s(), 0.2 + 0.2 + 100.0 / 300, 1e-12);
  EXPECT_NEAR(profile.DistanceAt(0.2), 30.0, 1e-12);
  EXPECT_NEAR(profile.VelocityAt(0.3), 300.0, 1e-9);
  EXPECT_NEAR(profile.StepTime(1), std::sqrt(2.0 / 1500), 1e-9);
}

TEST(MotionProfile, RandomProfilesStayWithinLimits) {
  std::mt19937 rng(14);
  std::uniform_int_distribution<int> steps(1, 5000);
  std::uniform_real_distribution<double> vmax(0.5, 500), accel(1, 5000);
  for (int i = 0; i < 200; ++i) {
    const int n = steps(rng);
    const double v = vmax(rng), a = accel(rng);
    SCOPED_TRACE(::testing::Message() << n << " steps, vmax " << v << ", accel " << a);
    const MotionProfile profile = MotionProfile::RestToRest(n, v, a);
    EXPECT_EQ(profile.steps(), n);
    EXPECT_NEAR(profile.duration_s(), ClosedFormDuration(n, v, a),
                1e-12 * profile.duration_s());
    ExpectWithinLimits(profile, v, a);
  }
}

TEST(MotionProfile, NothingToDo) {
  for (const MotionProfile& p :
       {MotionProfile(), MotionProfile::RestToRest(0, 300, 1500),
        MotionProfile::RestToRest(-5, 300, 1500), MotionProfile::RestToRest(5, 0, 1500)}) {
    EXPECT_EQ(p.steps(), 0);
    EXPECT_EQ(p.duration_s(), 0);
    EXPECT_EQ(p.StepsAt(1.0), 0);
  }
}

TEST(MotionProfile, StoppingBrakesWithinTheLimitAndEndsOnAWholeStep) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  for (int i = 0; i < 300; ++i) {
    const int n = 10 + static_cast<int>(fraction(rng) * 3000);
    const double v = 20 + fraction(rng) * 480, a = 50 + fraction(rng) * 4950;
    const MotionProfile profile = MotionProfile::RestToRest(n, v, a);
    const double t = fraction(rng) * profile.duration_s();
    const double brake = a * (0.5 + fraction(rng));  // gentler or harder than `a`
    const MotionProfile stopped = profile.StoppedAt(t, brake);
    SCOPED_TRACE(::testing::Message() << n << " steps, vmax " << v << ", accel " << a
                                      << ", stop at " << t << " s, brake " << brake);
    // Unchanged up to t, then no more than braking allows, never past the end.
    const double s = profile.DistanceAt(t), speed = profile.VelocityAt(t);
    for (int k = 0; k <= 50; ++k) {
      const double tk = t * k / 50.0;
      ASSERT_EQ(stopped.StepsAt(tk), profile.StepsAt(tk));
    }
    const double free_stop = s + speed * speed / (2 * brake);
    if (free_stop < n) {
      EXPECT_EQ(stopped.steps(), static_cast<int>(std::floor(free_stop + 1e-9)));
      EXPECT_NEAR(stopped.duration_s(), t + speed / brake, 1e-9);
    } else {
      EXPECT_EQ(stopped.steps(), n);  // already braking: the profile as it was
    }
    EXPECT_GE(stopped.steps(), profile.StepsAt(t));
    ExpectWithinLimits(stopped, v, std::max(a, brake));
  }
}

}  // namespace
}  // namespace hoikit::firmware
