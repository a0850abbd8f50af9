#include "hoikit/metrics/accel_error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hoikit {
namespace {

// Worked by hand: the prediction of one point is displaced by d at frame 2 of 5; the
// stencil [1, -2, 1] gives errors d, 2d, d at t = 0, 1, 2 (mean 4d/3).
TEST(AccelError, HandCheckedBothConventions) {
  const double d = 0.01;
  std::vector<Eigen::Matrix3Xd> gt(5, Eigen::Matrix3Xd::Zero(3, 1)), pred = gt;
  pred[2](0, 0) = d;
  const AccelErrorSummary vibe = AccelError(gt, pred, {}, 0.0);
  ASSERT_EQ(vibe.per_frame.size(), 3u);
  EXPECT_NEAR(vibe.per_frame[1], 2 * d, 1e-15);
  EXPECT_NEAR(vibe.mean, 4 * d / 3, 1e-15);
  const AccelErrorSummary arctic = AccelError(gt, pred, {}, 30.0);
  EXPECT_NEAR(arctic.mean, 4 * d / 3 * 900.0, 1e-10);
}

// VIBE / ARCTIC masking: an acceleration is dropped when any of its frames is invalid.
TEST(AccelError, MasksAccelerationsNextToMissingFrames) {
  const double d = 0.01;
  std::vector<Eigen::Matrix3Xd> gt(5, Eigen::Matrix3Xd::Zero(3, 1)), pred = gt;
  pred[2](0, 0) = d;
  const AccelErrorSummary s = AccelError(gt, pred, {true, true, true, true, false}, 0.0);
  EXPECT_EQ(s.count, 2);
  EXPECT_TRUE(std::isnan(s.per_frame[2]));
  EXPECT_NEAR(s.mean, 1.5 * d, 1e-15);
}

}  // namespace
}  // namespace hoikit
