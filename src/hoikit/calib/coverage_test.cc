#include <gtest/gtest.h>

#include <cmath>

#include "hoikit/calib/coverage.h"
#include "hoikit/core/error_stats.h"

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

TEST(Coverage, WarnsWhenBorderIsEmpty) {
  std::vector<Eigen::Vector2d> centre;
  for (int i = 0; i < 100; ++i) centre.emplace_back(900 + i, 500 + i % 10);
  const CoverageSummary narrow = ComputeCoverage(centre, 1920, 1080, {});
  EXPECT_LT(narrow.fraction, 0.05);
  EXPECT_EQ(narrow.outer_fraction, 0.0);
  EXPECT_FALSE(narrow.warning.empty());

  std::vector<Eigen::Vector2d> everywhere;
  for (int y = 0; y < 1080; y += 20) {
    for (int x = 0; x < 1920; x += 20) everywhere.emplace_back(x, y);
  }
  const CoverageSummary full = ComputeCoverage(everywhere, 1920, 1080, {});
  EXPECT_DOUBLE_EQ(full.fraction, 1.0);
  EXPECT_TRUE(full.warning.empty());
}

}  // namespace
}  // namespace hoikit
