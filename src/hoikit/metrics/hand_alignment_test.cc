#include "hoikit/metrics/hand_alignment.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <string>

#include "hoikit/metrics/hand_eval.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/random.h"

namespace hoikit {
namespace {

double MeanError(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return (a - b).colwise().norm().mean();
}

// +-3 on x, +-2 on y, +-1 on z: centred, with distinct principal axes.
Eigen::Matrix3Xd Axes() {
  Eigen::Matrix3Xd g(3, 6);
  g << 3, -3, 0, 0, 0, 0,  //
      0, 0, 2, -2, 0, 0,   //
      0, 0, 0, 0, 1, -1;
  return g;
}

TEST(AlignPa, RecoversASimilarityTransform) {
  std::mt19937 rng(4);
  const Eigen::Matrix3Xd gt = testing::RandomPoints(rng, 21);
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3Xd pred = ((2.5 * r) * gt).colwise() + Eigen::Vector3d(1, -2, 3);
  for (const PaConvention c :
       {PaConvention::kReflectionAllowed, PaConvention::kProperRotation}) {
    EXPECT_LT(MeanError(AlignPa(gt, pred, {c, 1e-8}), gt), 1e-7);
  }
}

// FreiHAND's align_w_scale does not forbid reflections: a mirrored prediction is
// aligned perfectly by R = diag(-1, 1, 1).
TEST(AlignPa, FreiHandConventionAlignsAMirrorImage) {
  const Eigen::Matrix3Xd gt = Axes();
  const Eigen::Matrix3Xd pred = Eigen::Vector3d(-1, 1, 1).asDiagonal() * gt;
  const PaTransform t = EstimatePaTransform(gt, pred);
  EXPECT_NEAR(t.rotation.determinant(), -1.0, 1e-12);
  EXPECT_LT(MeanError(ApplyPaTransform(t, pred), gt), 1e-7);
}

// Worked by hand: with det = +1 the best rotation also flips the least spread axis
// (z), R = diag(-1, 1, -1), scale s = (9 + 4 - 1) / (9 + 4 + 1) = 6/7, so the aligned
// points are s * diag(1, 1, -1) * gt: errors 3/7, 2/7 and 13/7 (twice each), mean 6/7.
TEST(AlignPa, ProperRotationConventionLeavesTheMirrorResidual) {
  const Eigen::Matrix3Xd gt = Axes();
  const Eigen::Matrix3Xd pred = Eigen::Vector3d(-1, 1, 1).asDiagonal() * gt;
  const PaTransform t = EstimatePaTransform(gt, pred, {PaConvention::kProperRotation, 0});
  EXPECT_NEAR(t.rotation.determinant(), 1.0, 1e-12);
  EXPECT_TRUE(t.rotation.isApprox(Eigen::Vector3d(-1, 1, -1).asDiagonal().toDenseMatrix(),
                                  1e-12));
  EXPECT_NEAR(t.scale, 6.0 / 7.0, 1e-12);
  EXPECT_NEAR(MeanError(ApplyPaTransform(t, pred), gt), 6.0 / 7.0, 1e-12);
}

// The 1e-8 added to each norm, as the reference: for pred = gt, s = ||g||^2 / s1^2
// (sum of singular values of the normalised problem) and the aligned set is
// g / s2 * s * s1 = g * (||g|| / (||g|| + 1e-8))^2.
TEST(AlignPa, AddsTheReferenceEpsilonToTheNorms) {
  const Eigen::Matrix3Xd gt = Axes();
  const PaTransform t = EstimatePaTransform(gt, gt);
  const double norm = gt.norm();
  EXPECT_DOUBLE_EQ(t.gt_norm, norm + 1e-8);
  EXPECT_DOUBLE_EQ(t.pred_norm, norm + 1e-8);
  const Eigen::Matrix3Xd aligned = ApplyPaTransform(t, gt);
  const double ratio = norm / (norm + 1e-8);
  EXPECT_NEAR(aligned(0, 0), 3.0 * ratio * ratio, 1e-14);
}

// align_by_trafo: rotate the vertices about their own mean, scale by s * s1 (no 1/s2),
// shift by the keypoint means' difference.
TEST(AlignByKeypointTransform, ReproducesTheReferenceFormula) {
  PaTransform t;
  t.rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.scale = 0.9;
  t.gt_norm = 0.2;
  t.pred_norm = 0.25;
  t.gt_mean = Eigen::Vector3d(0.1, 0.2, 0.3);
  t.pred_mean = Eigen::Vector3d(-0.1, 0.0, 0.5);
  Eigen::Matrix3Xd v(3, 2);
  v << 1, 3,  //
      0, 2,   //
      0, 0;
  const Eigen::Vector3d mean(2, 1, 0);
  const Eigen::Matrix3Xd out = AlignByKeypointTransform(t, v);
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d expected =
        t.rotation * (v.col(i) - mean) * 0.9 * 0.2 + (t.gt_mean - t.pred_mean) + mean;
    EXPECT_LT((out.col(i) - expected).norm(), 1e-15);
  }
}

// HO-3D's align_sc_tr: bone 0 -> 9 of the prediction gets the ground truth's length,
// then the wrist is put on the ground truth's wrist.
TEST(AlignScaleTranslation, MatchesBoneLengthAndWrist) {
  Eigen::Matrix3Xd gt = Eigen::Matrix3Xd::Zero(3, 21);
  Eigen::Matrix3Xd pred = Eigen::Matrix3Xd::Zero(3, 21);
  gt.col(0) << 1, 1, 1;
  gt.col(9) << 1, 1.1, 1;  // bone 0.1
  pred.col(0) << 0, 0, 0;
  pred.col(9) << 0.2, 0, 0;  // bone 0.2: halve
  pred.col(5) << 0, 0.4, 0;
  const Eigen::Matrix3Xd out = AlignScaleTranslation(gt, pred);
  EXPECT_LT((out.col(0) - gt.col(0)).norm(), 1e-15);
  EXPECT_LT((out.col(9) - Eigen::Vector3d(1.1, 1, 1)).norm(), 1e-15);
  EXPECT_LT((out.col(5) - Eigen::Vector3d(1, 1.2, 1)).norm(), 1e-15);
  // A zero-length predicted bone keeps the prediction's scale times the gt bone.
  const Eigen::Matrix3Xd zero = AlignScaleTranslation(gt, Eigen::Matrix3Xd::Zero(3, 21));
  EXPECT_LT((zero.col(5) - gt.col(0)).norm(), 1e-15);
}

TEST(PaOptions, CheckNamesTheBadOption) {
  EXPECT_NO_THROW(PaOptions{}.Check());
  PaOptions options;
  options.norm_epsilon = -1e-8;
  const std::string message =
      testing::ErrorMessage([&] { options.Check(); }, ErrorKind::kUsage);
  EXPECT_NE(message.find("PaOptions::norm_epsilon"), std::string::npos) << message;
  HandEvalOptions eval;
  eval.pa = options;
  EXPECT_THROW(eval.Check(), Error);
}

}  // namespace
}  // namespace hoikit
