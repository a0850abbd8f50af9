#include "hoikit/testing/matchers.h"

#include <gtest/gtest.h>

namespace hoikit {
namespace {

using ::testing::Not;
using testing::Degrees;
using testing::EigenNear;
using testing::IsNearRigid;

TEST(EigenNear, ComparesTheNormOfTheDifference) {
  const Eigen::Vector3d a(1.0, 2.0, 3.0);
  EXPECT_THAT(a + Eigen::Vector3d(3e-4, 0, 4e-4), EigenNear(a, 6e-4));
  EXPECT_THAT(a + Eigen::Vector3d(3e-4, 0, 4e-4), Not(EigenNear(a, 4.9e-4)));  // 5e-4 away
  EXPECT_THAT(Eigen::Matrix3d::Identity(), EigenNear(Eigen::Matrix3d::Identity(), 1e-15));
}

TEST(IsNearRigid, NeedsBothTheRotationAndTheTranslationClose) {
  const Rigid3d pose(Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY())),
                     Eigen::Vector3d(0.1, 0.2, 0.3));
  // Turned by 0.5 degrees about its own x axis, its origin in place.
  const Rigid3d turned =
      pose * Rigid3d(Eigen::Quaterniond(
                         Eigen::AngleAxisd(Degrees(0.5), Eigen::Vector3d::UnitX())),
                     Eigen::Vector3d::Zero());
  EXPECT_THAT(turned, IsNearRigid(pose, Degrees(0.6), 1e-3));
  EXPECT_THAT(turned, Not(IsNearRigid(pose, Degrees(0.4), 1.0)));
  Rigid3d moved = pose;
  moved.translation.x() += 2e-3;
  EXPECT_THAT(moved, IsNearRigid(pose, 1e-9, 3e-3));
  EXPECT_THAT(moved, Not(IsNearRigid(pose, 1.0, 1e-3)));
}

TEST(WrapAngle, IntoMinusPiToPi) {
  EXPECT_NEAR(testing::WrapAngle(3 * std::numbers::pi / 2), -std::numbers::pi / 2, 1e-15);
  EXPECT_EQ(testing::WrapAngle(-std::numbers::pi), std::numbers::pi);
}

}  // namespace
}  // namespace hoikit
