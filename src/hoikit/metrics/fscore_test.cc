#include "hoikit/metrics/fscore.h"

#include <gtest/gtest.h>

#include "hoikit/testing/random.h"

namespace hoikit {
namespace {

// Worked by hand. gt {0, 1}, pred {0.003, 0.5, 1.01} on the x axis.
// At 5 mm: gt matched 1/2 (precision), pred matched 1/3 (recall), F = 0.4.
// At 15 mm: 2/2 and 2/3, F = 0.8.
TEST(FScores, HandChecked) {
  Eigen::Matrix3Xd gt = Eigen::Matrix3Xd::Zero(3, 2), pred = Eigen::Matrix3Xd::Zero(3, 3);
  gt.row(0) << 0, 1;
  pred.row(0) << 0.003, 0.5, 1.01;
  const std::vector<double> th = {0.005, 0.015};
  const std::vector<FScore> f = FScores(gt, pred, th);
  EXPECT_DOUBLE_EQ(f[0].precision, 0.5);
  EXPECT_DOUBLE_EQ(f[0].recall, 1.0 / 3);
  EXPECT_NEAR(f[0].fscore, 0.4, 1e-15);
  EXPECT_DOUBLE_EQ(f[1].precision, 1.0);
  EXPECT_DOUBLE_EQ(f[1].recall, 2.0 / 3);
  EXPECT_NEAR(f[1].fscore, 0.8, 1e-15);
}

TEST(FScores, MatchIsStrictlyBelowTheThresholdAndEmptyIsZero) {
  Eigen::Matrix3Xd gt = Eigen::Matrix3Xd::Zero(3, 1), pred = Eigen::Matrix3Xd::Zero(3, 1);
  pred(0, 0) = 0.25;
  const std::vector<double> th = {0.25};
  EXPECT_EQ(FScores(gt, pred, th)[0].fscore, 0.0);
  EXPECT_EQ(FScores(gt, Eigen::Matrix3Xd(3, 0), th)[0].fscore, 0.0);
}

TEST(FScores, MatchesBruteForceOnRandomData) {
  std::mt19937 rng(7);
  const std::vector<double> th = {0.005, 0.015};
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::Matrix3Xd gt = testing::RandomPoints(rng, 300, 0.05);
    // Equal sizes (every other trial) take the same-index shortcut of MANO meshes.
    Eigen::Matrix3Xd pred =
        testing::RandomPoints(rng, trial % 2 ? 300 : 200 + trial, 0.05);
    if (trial % 2) pred = gt + testing::RandomPoints(rng, 300, 0.01);
    const Eigen::VectorXd d_gt = BruteForceNearestDistances(gt, pred);
    const Eigen::VectorXd d_pred = BruteForceNearestDistances(pred, gt);
    const std::vector<FScore> f = FScores(gt, pred, th);
    for (std::size_t k = 0; k < th.size(); ++k) {
      const double p = (d_gt.array() < th[k]).cast<double>().mean();
      const double r = (d_pred.array() < th[k]).cast<double>().mean();
      EXPECT_EQ(f[k].precision, p);
      EXPECT_EQ(f[k].recall, r);
      EXPECT_NEAR(f[k].fscore, p + r > 0 ? 2 * p * r / (p + r) : 0.0, 1e-15);
    }
  }
}

}  // namespace
}  // namespace hoikit
