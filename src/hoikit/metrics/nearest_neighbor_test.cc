#include "hoikit/metrics/nearest_neighbor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hoikit/testing/random.h"

namespace hoikit {
namespace {

TEST(PointIndex, MatchesBruteForceOnRandomData) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix3Xd points = testing::RandomPoints(rng, 1 + trial * 37);
    const Eigen::Matrix3Xd queries = testing::RandomPoints(rng, 200, 0.15);
    const PointIndex index(points);
    const Eigen::VectorXd expected = BruteForceNearestDistances(queries, points);
    const Eigen::VectorXd got = index.NearestDistances(queries);
    for (int i = 0; i < queries.cols(); ++i) {
      ASSERT_NEAR(got[i], expected[i], 1e-15);
      int nearest = -1;
      index.NearestDistance(queries.col(i), &nearest);
      ASSERT_NEAR((queries.col(i) - points.col(nearest)).norm(), expected[i], 1e-15);
      for (const double bound : {0.005, 0.02, 0.05}) {
        const double d = index.NearestDistanceBelow(queries.col(i), bound);
        if (expected[i] < bound) {
          ASSERT_NEAR(d, expected[i], 1e-15);
        } else {
          ASSERT_TRUE(std::isinf(d));
        }
      }
    }
  }
}

TEST(PointIndex, BelowIsStrict) {
  Eigen::Matrix3Xd points(3, 1);
  points << 0.25, 0, 0;
  const PointIndex index(points);
  EXPECT_TRUE(std::isinf(index.NearestDistanceBelow(Eigen::Vector3d::Zero(), 0.25)));
  EXPECT_EQ(index.NearestDistanceBelow(Eigen::Vector3d::Zero(), 0.2500001), 0.25);
}

TEST(PointIndex, EmptySetIsInfinitelyFar) {
  const PointIndex index(Eigen::Matrix3Xd(3, 0));
  int nearest = 7;
  EXPECT_TRUE(std::isinf(index.NearestDistance(Eigen::Vector3d::Zero(), &nearest)));
  EXPECT_EQ(nearest, -1);
}

}  // namespace
}  // namespace hoikit
