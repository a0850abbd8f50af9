#include "hoikit/core/random.h"

#include <gtest/gtest.h>

namespace hoikit {
namespace {

// The sessions a seed gives depend on every value these streams produce; the expected
// values pin them (a change here changes every synthetic session).
TEST(Rng, XorSeededStreamIsPinned) {
  Rng rng = Rng::FromXorSeed(7, 100);
  EXPECT_EQ(rng.Next(), 0x11972508a0d18b28ULL);
  EXPECT_EQ(rng.Next(), 0x7326a36e6d7c61beULL);
  EXPECT_EQ(rng.Next(), 0x0e8ee8dd6f1fdf29ULL);
  EXPECT_EQ(rng.Uniform(), 0.23094472227008256);
  EXPECT_EQ(rng.NormalUnpaired(), -1.761332544938359);
  EXPECT_EQ(rng.Below(6), 1);
  Rng other = Rng::FromXorSeed(1, 11);
  EXPECT_EQ(other.Uniform(0.9, 1.1), 0.98263402402297861);
  EXPECT_EQ(other.NormalUnpaired(), 1.0457532499096964);
}

TEST(Rng, NormalKeepsTheSecondValueOfEachPair) {
  Rng paired(3, 1), unpaired(3, 1);
  const double first = paired.Normal();
  EXPECT_EQ(first, unpaired.NormalUnpaired());
  paired.Normal();            // the spare: no uniforms drawn
  unpaired.NormalUnpaired();  // two more uniforms
  EXPECT_NE(paired.Next(), unpaired.Next());
}

TEST(Rng, BelowStaysInRange) {
  Rng rng(5);
  int counts[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4000; ++i) {
    const int k = rng.Below(4);
    ASSERT_GE(k, 0);
    ASSERT_LT(k, 4);
    ++counts[k];
  }
  for (const int c : counts) EXPECT_NEAR(c, 1000, 150);
}

TEST(Rng, FromStateIsSplitMix64) {
  // SplitMix64's published first outputs from state 0.
  Rng rng = Rng::FromState(0);
  EXPECT_EQ(rng.Next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(rng.Next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(rng.Next(), 0x06c45d188009454fULL);
}

}  // namespace
}  // namespace hoikit
