#include "hoikit/core/median.h"

#include <gtest/gtest.h>

#include <vector>

namespace hoikit {
namespace {

TEST(Median, OddAndEvenCounts) {
  EXPECT_EQ(Median({5.0, 1.0, 3.0}), 3.0);
  EXPECT_EQ(Median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_EQ(Median({7.0}), 7.0);
  EXPECT_EQ(Median({}), 0.0);
}

TEST(UpperMedian, TakesTheUpperMiddleOfAnEvenCount) {
  EXPECT_EQ(UpperMedian(std::vector<double>{5.0, 1.0, 3.0}), 3.0);
  EXPECT_EQ(UpperMedian(std::vector<double>{4.0, 1.0, 3.0, 2.0}), 3.0);
  EXPECT_EQ(UpperMedian(std::vector<int>{1920, 1280, 4096, 640}), 1920);
}

}  // namespace
}  // namespace hoikit
