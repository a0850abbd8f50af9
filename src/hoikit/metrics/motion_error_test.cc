#include "hoikit/metrics/motion_error.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "hoikit/core/error.h"
#include "hoikit/metrics/action_accuracy.h"

namespace hoikit {
namespace {

Eigen::Matrix3d Turn(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

TEST(MotionErrorTest, ClosedForms) {
  // Every joint 1 cm off; translations off by (3, 4, 0) cm; rotations about z by
  // 0.1, 0.2, 0.3 rad against the identity.
  std::vector<Eigen::Matrix3Xd> truth(3, Eigen::Matrix3Xd::Zero(3, 21)), pred = truth;
  for (auto& p : pred) p.row(1).setConstant(0.01);
  EXPECT_NEAR(MeanJointError(pred, truth), 0.01, 1e-15);
  EXPECT_NEAR(MeanTranslationError({{0.03, 0.04, 0}, {0, 0, 0}}, {{0, 0, 0}, {0, 0, 0.05}}),
              0.05, 1e-15);
  const std::vector<Eigen::Matrix3d> rotations = {Turn({0, 0, 1}, 0.1), Turn({0, 0, 1}, 0.2),
                                                  Turn({0, 0, 1}, 0.3)};
  EXPECT_NEAR(MeanRotationError(rotations, std::vector<Eigen::Matrix3d>(
                                               3, Eigen::Matrix3d::Identity())),
              0.2, 1e-12);
  // A half turn and a rounding-level identity stay finite (clamped arccos).
  EXPECT_NEAR(MeanRotationError({Turn({1, 0, 0}, M_PI)}, {Eigen::Matrix3d::Identity()}),
              M_PI, 1e-7);
  EXPECT_EQ(MeanRotationError({Eigen::Matrix3d::Identity() * (1 + 1e-16)},
                              {Eigen::Matrix3d::Identity()}),
            0.0);
}

// Seed 003 Eq. 12 computed independently with numpy (np.linalg.norm, np.trace,
// np.arccos on Rodrigues rotations) on the same formula-made data.
TEST(MotionErrorTest, MatchesNumpy) {
  constexpr int kFrames = 7;
  std::vector<Eigen::Matrix3Xd> jp, jt;
  std::vector<Eigen::Vector3d> tp, tt;
  std::vector<Eigen::Matrix3d> rp, rt;
  for (int k = 0; k < kFrames; ++k) {
    Eigen::Matrix3Xd truth(3, 21), pred(3, 21);
    for (int i = 0; i < 21; ++i) {
      truth.col(i) << std::sin(0.3 * k + 0.1 * i), std::cos(0.2 * k * i), 0.01 * i;
      pred.col(i) = truth.col(i) + Eigen::Vector3d(0.002 * std::sin(i + k),
                                                   0.003 * std::cos(2 * i - k),
                                                   0.001 * (i % 5));
    }
    jt.push_back(truth);
    jp.push_back(pred);
    tp.emplace_back(0.01 * k, 0.02, -0.005 * k * k);
    tt.emplace_back(0.011 * k, 0.018, -0.004 * k * k);
    rp.push_back(Turn({1.0, double(k), 2.0}, 0.1 * k + 0.05));
    rt.push_back(Turn({1.0, k + 0.5, 2.0}, 0.12 * k + 0.03));
  }
  EXPECT_NEAR(MeanJointError(jp, jt), 0.003342855366181996, 1e-12);
  EXPECT_NEAR(MeanTranslationError(tp, tt), 0.013968833448443038, 1e-12);
  EXPECT_NEAR(MeanRotationError(rp, rt), 0.05407032252347913, 1e-12);
}

TEST(MotionErrorTest, MismatchedInputsAreErrors) {
  EXPECT_THROW(MeanTranslationError({{0, 0, 0}}, {}), Error);
  EXPECT_THROW(MeanRotationError({}, {}), Error);
  EXPECT_THROW(MeanJointError({Eigen::Matrix3Xd::Zero(3, 21)}, {Eigen::Matrix3Xd::Zero(3, 20)}),
               Error);
}

TEST(ActionAccuracyTest, TopOneAndTopFive) {
  // Six classes. Sample 0: label best (top-1). Sample 1: label 3rd (top-5 only).
  // Sample 2: label last (neither). Sample 3: label tied with the best (counts).
  Eigen::VectorXd a(6), b(6), c(6), d(6), e(6);
  a << 0.9, 0.1, 0.0, 0.0, 0.0, 0.0;
  b << 0.5, 0.3, 0.1, 0.05, 0.05, 0.0;
  c << 0.3, 0.2, 0.2, 0.1, 0.1, 0.05;
  d << 0.4, 0.4, 0.1, 0.1, 0.0, 0.0;
  e << 0.3, 0.2, 0.2, 0.1, 0.1, 0.1;
  const std::vector<Eigen::VectorXd> scores = {a, b, c, d};
  const std::vector<int> labels = {0, 2, 5, 1};
  EXPECT_DOUBLE_EQ(TopKAccuracy(scores, labels, 1), 0.5);
  EXPECT_DOUBLE_EQ(TopKAccuracy(scores, labels, 5), 0.75);
  // A label sharing the lowest score with classes 3 and 4: 3 classes score higher, so
  // it is within the top 4 but not the top 3.
  EXPECT_DOUBLE_EQ(TopKAccuracy({e}, {5}, 3), 0.0);
  EXPECT_DOUBLE_EQ(TopKAccuracy({e}, {5}, 4), 1.0);
  EXPECT_THROW(TopKAccuracy(scores, {0, 1, 2, 6}, 1), Error);
  EXPECT_THROW(TopKAccuracy(scores, {0, 1}, 1), Error);
}

}  // namespace
}  // namespace hoikit
