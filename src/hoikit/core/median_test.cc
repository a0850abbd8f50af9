#include "hoikit/core/median.h"
#include "hoikit/core/percentile.h"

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

TEST(Percentile, NearestRankOfTwentyValues) {
  std::vector<double> v;
  for (int i = 20; i >= 1; --i) v.push_back(i);  // 1 ... 20, shuffled order irrelevant
  EXPECT_EQ(Percentile(v, 95), 19);  // rank ceil(0.95 * 20) = 19
  EXPECT_EQ(Percentile(v, 50), 10);
  EXPECT_EQ(Percentile(v, 100), 20);
  EXPECT_EQ(Percentile(v, 0), 1);
  EXPECT_EQ(Percentile({}, 95), 0);
}

}  // namespace
}  // namespace hoikit
