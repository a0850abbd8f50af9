#include "hoikit/metrics/pose_error.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>

#include "hoikit/testing/random.h"

namespace hoikit {
namespace {

ObjectPose RandomPose(std::mt19937& rng, double spread) {
  std::normal_distribution<double> n(0.0, 1.0);
  ObjectPose p;
  p.rotation =
      Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
  p.translation = Eigen::Vector3d(n(rng), n(rng), n(rng)) * spread;
  return p;
}

TEST(AddError, HandCheckedTranslation) {
  std::mt19937 rng(1);
  const Eigen::Matrix3Xd x = testing::RandomPoints(rng, 100);
  ObjectPose gt, est;
  est.translation = Eigen::Vector3d(0.0, 0.03, 0.04);
  EXPECT_NEAR(AddError(est, gt, x), 0.05, 1e-15);
  EXPECT_NEAR(AddSError(est, gt, ObjectModelPoints(x)), AddSBruteForce(est, gt, x),
              1e-15);
}

// A symmetric object (the six points +-e_i) turned by 90 degrees about z: ADD sees the
// turn, ADD-S does not.
TEST(AddSError, SymmetricObjectIsInvariant) {
  Eigen::Matrix3Xd x(3, 6);
  x << 1, -1, 0, 0, 0, 0,  //
      0, 0, 1, -1, 0, 0,   //
      0, 0, 0, 0, 1, -1;
  ObjectPose gt, est;
  est.rotation = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ())
                     .toRotationMatrix();
  EXPECT_NEAR(AddError(est, gt, x), 4 * std::sqrt(2.0) / 6, 1e-12);
  EXPECT_NEAR(AddSError(est, gt, ObjectModelPoints(x)), 0.0, 1e-12);
}

TEST(AddSError, MatchesBruteForceOnRandomPoses) {
  std::mt19937 rng(2);
  const Eigen::Matrix3Xd x = testing::RandomPoints(rng, 500, 0.05);
  const ObjectModelPoints model(x);
  for (int i = 0; i < 100; ++i) {
    const ObjectPose gt = RandomPose(rng, 0.5);
    ObjectPose est = i % 2 ? RandomPose(rng, 0.5) : gt;
    est.translation += Eigen::Vector3d(0.001 * i, 0, 0);
    EXPECT_NEAR(AddSError(est, gt, model), AddSBruteForce(est, gt, x), 1e-14);
  }
}

// seed 003 Eq. 12 / BOP `re`: the geodesic angle; clamped at +-1 for rounding.
TEST(RotationErrorRad, GeodesicAngle) {
  const Eigen::Matrix3d a =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  const Eigen::Matrix3d b =
      a * Eigen::AngleAxisd(0.25, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(RotationErrorRad(a, b), 0.25, 1e-12);
  EXPECT_EQ(RotationErrorRad(a, a), 0.0);
  const Eigen::Matrix3d flip = Eigen::Vector3d(1, -1, -1).asDiagonal();
  EXPECT_NEAR(RotationErrorRad(flip, Eigen::Matrix3d::Identity()), std::numbers::pi,
              1e-12);
  EXPECT_DOUBLE_EQ(TranslationError(Eigen::Vector3d(3, 4, 0), Eigen::Vector3d::Zero()),
                   5);
}

TEST(AddCorrect, StrictlyBelowATenthOfTheDiameter) {
  EXPECT_TRUE(AddCorrect(0.0099, 0.1));
  EXPECT_FALSE(AddCorrect(0.25, 2.5, 0.1) && 0.25 >= 0.1 * 2.5);
  Eigen::Matrix3Xd x(3, 3);
  x << 0, 1, 0.5,  //
      0, 0, 2,     //
      0, 0, 0;
  EXPECT_NEAR(ModelDiameter(x), std::sqrt(0.25 + 4), 1e-15);
}

}  // namespace
}  // namespace hoikit
