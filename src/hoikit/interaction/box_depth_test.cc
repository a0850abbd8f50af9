#include "hoikit/interaction/box_depth.h"

#include <gtest/gtest.h>

namespace hoikit {
namespace {

// 100 x 80 image: background at 1.500 m, a square [40, 60) x [30, 50) at 0.500 m
// whose left column x = 40..44 has no depth.
DepthImage Scene() {
  DepthImage d(100, 80);
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 100; ++x) {
      const bool square = x >= 40 && x < 60 && y >= 30 && y < 50;
      d.at(x, y) = square ? (x < 45 ? 0 : 500) : 1500;
    }
  }
  return d;
}

TEST(BoxDepth, MedianOfTheValidPixelsWithHolesCounted) {
  const DepthImage d = Scene();
  BoxDepthOptions options;
  options.inner_fraction = 1.0;
  const DepthSummary s = DepthOfBox(d, PixelBox{40, 30, 59, 49}, options);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.pixels, 400);
  EXPECT_EQ(s.holes, 100);
  EXPECT_EQ(s.valid, 300);
  EXPECT_DOUBLE_EQ(s.median_m, 0.5);
  EXPECT_DOUBLE_EQ(s.near_m, 0.5);
}

TEST(BoxDepth, TheInnerPartIgnoresTheBackgroundAtTheEdges) {
  const DepthImage d = Scene();
  // A loose box around the square: 30 % background on each side.
  const PixelBox loose{34, 24, 65, 55};
  BoxDepthOptions whole;
  whole.inner_fraction = 1.0;
  EXPECT_GT(DepthOfBox(d, loose, whole).far_m, 1.4);
  const DepthSummary inner = DepthOfBox(d, loose, BoxDepthOptions{});
  EXPECT_DOUBLE_EQ(inner.median_m, 0.5);
}

TEST(BoxDepth, ExclusionLeavesOutTheCoveringBoxUnlessTooLittleRemains) {
  const DepthImage d = Scene();
  BoxDepthOptions options;
  options.inner_fraction = 1.0;
  // The background box [0, 99] x [0, 29] excluding the top half: still background.
  const PixelBox top{0, 0, 99, 29}, left{0, 0, 49, 29};
  const PixelMask left_mask = PixelMask::FromBox(left);
  const DepthSummary s = DepthOfBox(d, top, options, {&left_mask});
  EXPECT_TRUE(s.excluded);
  EXPECT_EQ(s.pixels, 50 * 30);
  const PixelBox all{-10, -10, 200, 200};
  const PixelMask all_mask = PixelMask::FromBox(all);
  const DepthSummary fallback = DepthOfBox(d, top, options, {&all_mask});
  EXPECT_FALSE(fallback.excluded);
  EXPECT_EQ(fallback.pixels, 100 * 30);
}

TEST(BoxDepth, ADepthRangeKeepsWhatIsSeenBehindTheMask) {
  const DepthImage d = Scene();
  BoxDepthOptions options;
  options.inner_fraction = 1.0;
  // A mask over the whole image, excluding only depths of 0.4-0.6 m: the square goes,
  // the background stays.
  const PixelMask all = PixelMask::FromBox({-10, -10, 200, 200});
  const DepthSummary s = DepthOfBox(d, PixelBox{30, 20, 69, 59}, options, {&all, 0.4, 0.6}, false);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.valid, 40 * 40 - 400);
  EXPECT_DOUBLE_EQ(s.near_m, 1.5);
  EXPECT_FALSE(DepthOfBox(d, PixelBox{45, 30, 59, 49}, options, {&all, 0.4, 0.6}, false).ok);
}

TEST(BoxDepth, NoDepthOutsideTheImageOrInAnEmptyOne) {
  const DepthImage d = Scene();
  EXPECT_FALSE(DepthOfBox(d, PixelBox{200, 200, 300, 300}, {}).ok);
  EXPECT_FALSE(DepthOfBox(DepthImage{}, PixelBox{0, 0, 10, 10}, {}).ok);
  EXPECT_FALSE(DepthAtPixel(d, {41, 40}, 1).has_value());  // in the hole
  EXPECT_DOUBLE_EQ(*DepthAtPixel(d, {50, 40}, 1), 0.5);
  EXPECT_DOUBLE_EQ(*DepthAtPixel(d, {44, 40}, 1), 0.5);  // window reaches x = 45
  EXPECT_FALSE(DepthAtPixel(d, {-5, 40}, 1).has_value());
}

}  // namespace
}  // namespace hoikit
