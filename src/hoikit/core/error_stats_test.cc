#include "hoikit/core/error_stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hoikit {
namespace {

TEST(ErrorStats, KnownValues) {
  const ErrorStats stats = ComputeErrorStats({1.0, 2.0, 3.0, 4.0});
  EXPECT_EQ(stats.count, 4);
  EXPECT_DOUBLE_EQ(stats.mean_px, 2.5);
  EXPECT_DOUBLE_EQ(stats.median_px, 2.5);
  EXPECT_DOUBLE_EQ(stats.max_px, 4.0);
  EXPECT_NEAR(stats.std_px, std::sqrt(1.25), 1e-12);
  EXPECT_NEAR(stats.rms_px, std::sqrt(7.5), 1e-12);
  EXPECT_EQ(ComputeErrorStats({}).count, 0);
}

TEST(ErrorStats, UnsortedInputAndOddCount) {
  const ErrorStats s = ComputeErrorStats({3.0, 1.0, 4.0, 2.0});
  EXPECT_EQ(s.count, 4);
  EXPECT_DOUBLE_EQ(s.mean_px, 2.5);
  EXPECT_DOUBLE_EQ(s.median_px, 2.5);
  EXPECT_DOUBLE_EQ(s.rms_px, std::sqrt(30.0 / 4.0));
  EXPECT_DOUBLE_EQ(s.std_px, std::sqrt(1.25));
  EXPECT_DOUBLE_EQ(s.max_px, 4.0);
  EXPECT_DOUBLE_EQ(ComputeErrorStats({5.0, 1.0, 3.0}).median_px, 3.0);
  const ErrorStats empty = ComputeErrorStats({});
  EXPECT_EQ(empty.rms_px, 0.0);
  EXPECT_EQ(empty.median_px, 0.0);
}

}  // namespace
}  // namespace hoikit
