#include "hoikit/interaction/pixel_box.h"

#include <gtest/gtest.h>

#include <limits>

namespace hoikit {
namespace {

TEST(PixelBox, OverlapMeasuresByHand) {
  const PixelBox a{0, 0, 10, 10}, b{5, 5, 15, 25};
  EXPECT_DOUBLE_EQ(IntersectionArea(a, b), 25.0);
  EXPECT_DOUBLE_EQ(IntersectionOverUnion(a, b), 25.0 / (100.0 + 200.0 - 25.0));
  EXPECT_DOUBLE_EQ(CoveredFraction(a, b), 0.25);
  EXPECT_DOUBLE_EQ(CoveredFraction(b, a), 0.125);
  EXPECT_DOUBLE_EQ(IntersectionArea(a, PixelBox{20, 20, 30, 30}), 0.0);
  EXPECT_DOUBLE_EQ(IntersectionOverUnion(PixelBox{}, PixelBox{}), 0.0);
}

TEST(PixelBox, ExpandAndValidity) {
  const PixelBox a{10, 20, 30, 60};
  const PixelBox grown = a.Expanded(0.5);
  EXPECT_DOUBLE_EQ(grown.x0, 0.0);
  EXPECT_DOUBLE_EQ(grown.y1, 80.0);
  const PixelBox shrunk = a.Expanded(-0.25);
  EXPECT_DOUBLE_EQ(shrunk.Width(), 10.0);
  EXPECT_DOUBLE_EQ(shrunk.Height(), 20.0);
  EXPECT_EQ(shrunk.Centre(), a.Centre());
  EXPECT_TRUE(a.IsValid());
  EXPECT_FALSE((PixelBox{5, 0, 4, 1}).IsValid());
  EXPECT_FALSE((PixelBox{0, 0, std::numeric_limits<double>::quiet_NaN(), 1}).IsValid());
}

}  // namespace
}  // namespace hoikit
