#include "hoikit/ranging/touch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hoikit/core/error.h"
#include "hoikit/ranging/one_euro.h"

namespace hoikit {
namespace {

TEST(Touch, HysteresisPreventsChatter) {
  TouchTracker t;
  EXPECT_EQ(t.Update(0.8).size(), 0u);
  EXPECT_EQ(t.Update(0.5), std::vector<TouchEvent>{TouchEvent::kHoverStart});
  EXPECT_EQ(t.Update(0.29), std::vector<TouchEvent>{TouchEvent::kPress});
  // Noise around the press threshold: no release until above release_distance.
  for (double d : {0.31, 0.29, 0.32, 0.30}) EXPECT_TRUE(t.Update(d).empty()) << d;
  EXPECT_EQ(t.state(), TouchState::kPressed);
  EXPECT_EQ(t.Update(0.34), std::vector<TouchEvent>{TouchEvent::kRelease});
  EXPECT_EQ(t.state(), TouchState::kHover);
}

TEST(Touch, LostHandReleasesAfterHoldFrames) {
  TouchTracker t;
  t.Update(0.2);
  EXPECT_EQ(t.state(), TouchState::kPressed);
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(t.Update(std::nullopt).empty());
  const auto events = t.Update(std::nullopt);
  EXPECT_EQ(events,
            (std::vector<TouchEvent>{TouchEvent::kRelease, TouchEvent::kHoverEnd}));
  TouchOptions bad;
  bad.release_distance = 0.2;
  EXPECT_THROW(bad.Check(), Error);
}

TEST(OneEuro, SmoothsAtRestAndReportsItsLag) {
  OneEuroOptions o;
  OneEuroFilter f(o);
  double t = 0.0;
  for (int i = 0; i < 100; ++i, t += 1.0 / 30) EXPECT_NEAR(f.Filter(0.5, t), 0.5, 1e-12);
  EXPECT_NEAR(f.lag(), 1.0 / (2 * std::numbers::pi * o.min_cutoff), 1e-9);
  // A ramp: the output trails by about the reported lag times the speed.
  double out = 0.0;
  for (int i = 0; i < 300; ++i, t += 1.0 / 30) out = f.Filter(0.5 + 0.3 * t, t);
  const double trailing = (0.5 + 0.3 * (t - 1.0 / 30) - out) / 0.3;
  EXPECT_GT(f.lag(), 0.0);
  EXPECT_NEAR(trailing, f.lag(), 0.5 * f.lag() + 1.0 / 30);
}

}  // namespace
}  // namespace hoikit
