#include "hoikit/metrics/point_errors.h"

#include <gtest/gtest.h>

namespace hoikit {
namespace {

TEST(PckThresholds, AreNumpyLinspace) {
  const std::vector<double> t = PckThresholds({});
  ASSERT_EQ(t.size(), 100u);
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_EQ(t.back(), 0.05);
  EXPECT_DOUBLE_EQ(t[1], 0.05 / 99);
}

// Worked by hand: one point, errors 0, 0.01, 0.05, 0.06 m over four frames. PCK (<=)
// is 1/4 for t_0..t_19 (t_19 = 0.0096), 1/2 for t_20..t_98, 3/4 at t_99 = 0.05
// (0.05 <= 0.05). Trapezoid sum / h = 19 * 0.25 + 0.375 + 78 * 0.5 + 0.625 = 44.75
// over a range of 99 h: AUC = 44.75 / 99.
TEST(PointErrorAccumulator, HandCheckedPckAndAuc) {
  PointErrorAccumulator acc(1, {});
  for (const double e : {0.0, 0.01, 0.05, 0.06}) acc.Add(Eigen::VectorXd::Constant(1, e));
  const PointErrorSummary s = acc.Summarise();
  EXPECT_EQ(s.num_frames, 4);
  EXPECT_NEAR(s.mean, 0.03, 1e-15);
  EXPECT_EQ(s.pck[0], 0.25);
  EXPECT_EQ(s.pck[19], 0.25);
  EXPECT_EQ(s.pck[20], 0.5);
  EXPECT_EQ(s.pck[98], 0.5);
  EXPECT_EQ(s.pck[99], 0.75);
  EXPECT_NEAR(s.auc, 44.75 / 99.0, 1e-14);
}

// The mean and AUC are means over point indices of per-index values.
TEST(PointErrorAccumulator, AveragesPerPointThenOverPoints) {
  PointErrorAccumulator acc(2, {0.0, 1.0, 2});  // thresholds {0, 1}
  Eigen::VectorXd e(2);
  e << 0.0, 2.0;
  acc.Add(e);
  e << 1.0, 2.0;
  acc.Add(e);
  const PointErrorSummary s = acc.Summarise();
  EXPECT_DOUBLE_EQ(s.mean, (0.5 + 2.0) / 2);
  // Point 0: pck {0.5, 1} -> auc 0.75; point 1: {0, 0} -> 0.
  EXPECT_DOUBLE_EQ(s.auc, 0.375);
  EXPECT_DOUBLE_EQ(s.pck[1], 0.5);
}

TEST(PointErrorAccumulator, MergeEqualsSequentialAdds) {
  PointErrorAccumulator a(3, {}), b(3, {}), all(3, {});
  for (int i = 0; i < 10; ++i) {
    const Eigen::VectorXd e = Eigen::VectorXd::Random(3).cwiseAbs() * 0.06;
    (i < 4 ? a : b).Add(e);
    all.Add(e);
  }
  a.Merge(b);
  EXPECT_NEAR(a.Summarise().mean, all.Summarise().mean, 1e-15);
  EXPECT_EQ(a.Summarise().auc, all.Summarise().auc);
}

}  // namespace
}  // namespace hoikit
