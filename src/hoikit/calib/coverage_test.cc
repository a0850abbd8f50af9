#include <gtest/gtest.h>

#include <cmath>

#include "hoikit/calib/coverage.h"

namespace hoikit {
namespace {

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
