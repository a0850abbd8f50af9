#include "hoikit/metrics/ycb_auc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace hoikit {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Worked by hand: d = {0.02, 0.04}: rec = [0, .02, .04, .1], prec = [0, .5, 1, 1];
// AUC = (.02 * .5 + .02 * 1 + .06 * 1) * 10 = 0.9.
TEST(YcbVideoAuc, HandChecked) {
  const std::vector<double> d = {0.04, 0.02};
  EXPECT_NEAR(YcbVideoAuc(d), 0.9, 1e-15);
  EXPECT_EQ(FractionBelow(d), 0.0);  // 0.02 is not < 0.02
}

// Ties: d = {.01, .01, .02}: rec = [0, .01, .01, .02, .1], prec = [0, 1/3, 2/3, 1, 1];
// only the indices where rec changes count, so the tie contributes with the first
// accuracy (1/3): AUC = (.01/3 + .01 + .08) * 10 = 0.9333...
TEST(YcbVideoAuc, TieCountsWithTheFirstAccuracy) {
  const std::vector<double> d = {0.01, 0.02, 0.01};
  EXPECT_NEAR(YcbVideoAuc(d), (0.01 / 3 + 0.01 + 0.08) * 10, 1e-15);
}

// Infinity: above 0.1 m, missing (inf) and NaN entries leave the curve but count in n:
// d = {.01, inf, .5, NaN}: rec = [0, .01, .1], prec = [0, 1/4, 1/4]: AUC = 0.25.
TEST(YcbVideoAuc, InfiniteAndLargeEntriesCountInN) {
  const std::vector<double> d = {0.01, kInf, 0.5, std::nan("")};
  EXPECT_NEAR(YcbVideoAuc(d), 0.25, 1e-15);
  EXPECT_EQ(FractionBelow(d), 0.25);
  EXPECT_EQ(YcbVideoAuc(std::vector<double>{kInf, 0.2}), 0.0);
  EXPECT_EQ(YcbVideoAuc(std::vector<double>{}), 0.0);
}

// Exactly 0.1 is kept (the toolbox sets D > 0.1 to inf), and each step takes the
// accuracy at its right end: {0.1} gives rec = [0, .1, .1], prec = [0, 1, 1], AUC 1.
TEST(YcbVideoAuc, BoundaryIsKept) {
  EXPECT_NEAR(YcbVideoAuc(std::vector<double>{0.1}), 1.0, 1e-15);
  EXPECT_EQ(YcbVideoAuc(std::vector<double>{0.1000001}), 0.0);
  const std::vector<double> all_zero = {0.0, 0.0};
  EXPECT_NEAR(YcbVideoAuc(all_zero), 1.0, 1e-15);
}

}  // namespace
}  // namespace hoikit
