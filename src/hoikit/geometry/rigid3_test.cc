#include "hoikit/geometry/rigid3.h"

#include <gtest/gtest.h>

#include <random>

namespace hoikit {
namespace {

Rigid3d RandomRigid(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return Rigid3d(q.normalized(), Eigen::Vector3d(n(rng), n(rng), n(rng)));
}

TEST(Rigid3d, InverseComposesToIdentity) {
  std::mt19937 rng(1);
  for (int i = 0; i < 2000; ++i) {
    const Rigid3d a_from_b = RandomRigid(rng);
    const Rigid3d id = a_from_b * a_from_b.Inverse();
    EXPECT_LT(RotationDistance(id, Rigid3d()), 1e-12);
    EXPECT_LT(id.translation.norm(), 1e-12);
  }
}

TEST(Rigid3d, CompositionMatchesMatrixProductAndPointMapping) {
  std::mt19937 rng(2);
  for (int i = 0; i < 2000; ++i) {
    const Rigid3d a_from_b = RandomRigid(rng);
    const Rigid3d b_from_c = RandomRigid(rng);
    const Eigen::Matrix4d m = a_from_b.ToMatrix4() * b_from_c.ToMatrix4();
    EXPECT_TRUE((a_from_b * b_from_c).ToMatrix4().isApprox(m, 1e-12));
    const Eigen::Vector3d x_in_c(0.3, -0.2, 1.7);
    const Eigen::Vector3d via = a_from_b * (b_from_c * x_in_c);
    EXPECT_LT((via - (a_from_b * b_from_c) * x_in_c).norm(), 1e-12);
  }
}

TEST(Rigid3d, MatrixRoundTripAndReorthonormalisation) {
  std::mt19937 rng(3);
  for (int i = 0; i < 1000; ++i) {
    const Rigid3d t = RandomRigid(rng);
    EXPECT_TRUE(Rigid3d::FromMatrix(t.ToMatrix4()).ToMatrix4().isApprox(t.ToMatrix4(),
                                                                       1e-12));
  }
  Eigen::Matrix4d noisy = Rigid3d().ToMatrix4();
  noisy(0, 1) = 1e-7;  // as after printing a matrix with few digits
  const Eigen::Matrix3d r = Rigid3d::FromMatrix(noisy).RotationMatrix();
  EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
}

TEST(Rigid3d, InterpolateEndsAndMidpoint) {
  const Rigid3d a;
  const Rigid3d b(Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ())),
                  Eigen::Vector3d(2, 0, 0));
  EXPECT_LT(RotationDistance(Interpolate(a, b, 0.0), a), 1e-12);
  EXPECT_LT(RotationDistance(Interpolate(a, b, 1.0), b), 1e-12);
  const Rigid3d mid = Interpolate(a, b, 0.5);
  EXPECT_NEAR(RotationDistance(mid, a), 0.5, 1e-12);
  EXPECT_NEAR(mid.translation.x(), 1.0, 1e-12);
}

TEST(Rigid3d, RotationDistanceIsAccurateForTinyAngles) {
  const Rigid3d a;
  const Rigid3d b(Eigen::Quaterniond(Eigen::AngleAxisd(1e-9, Eigen::Vector3d::UnitX())),
                  Eigen::Vector3d::Zero());
  EXPECT_NEAR(RotationDistance(a, b), 1e-9, 1e-15);
}

}  // namespace
}  // namespace hoikit
