#include "hoikit/io/calibration/reprojection_stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hoikit {
namespace {

TEST(ReprojectionStats, KnownValues) {
  const ReprojectionStats s = ComputeReprojectionStats({3.0, 1.0, 4.0, 2.0});
  EXPECT_EQ(s.num_corners, 4);
  EXPECT_DOUBLE_EQ(s.mean_px, 2.5);
  EXPECT_DOUBLE_EQ(s.median_px, 2.5);
  EXPECT_DOUBLE_EQ(s.rms_px, std::sqrt(30.0 / 4.0));
  EXPECT_DOUBLE_EQ(s.std_px, std::sqrt(1.25));
  EXPECT_DOUBLE_EQ(s.max_px, 4.0);
  EXPECT_DOUBLE_EQ(ComputeReprojectionStats({5.0, 1.0, 3.0}).median_px, 3.0);
  const ReprojectionStats empty = ComputeReprojectionStats({});
  EXPECT_EQ(empty.num_corners, 0);
  EXPECT_EQ(empty.rms_px, 0.0);
}

}  // namespace
}  // namespace hoikit
