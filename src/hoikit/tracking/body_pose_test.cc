#include "hoikit/tracking/body_pose.h"

#include <gtest/gtest.h>

#include <numbers>

#include "hoikit/core/error.h"
#include "hoikit/tracking/body_views.h"
#include "hoikit/tracking/testing.h"

namespace hoikit {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

std::vector<BodyView> ObjectViews(const testing::TestSequence& s, int step) {
  return MakeBodyViews(s.rig, s.steps[step], s.object_markers, Rigid3d());
}

TEST(BodyPose, ExactObservationsGiveTheExactPose) {
  const testing::TestSequence s = testing::MakeTestSequence(3, 0.0, 1);
  for (int step = 0; step < 3; ++step) {
    const BodyPoseResult r =
        EstimateBodyPose(ObjectViews(s, step), {}, BodyPoseOptions());
    ASSERT_TRUE(r.ok) << r.failure;
    EXPECT_LT(RotationDistance(r.ref_from_body, s.box_from_object[step]), 1e-8);
    EXPECT_LT(TranslationDistance(r.ref_from_body, s.box_from_object[step]), 1e-9);
    EXPECT_LT(r.rms_px, 1e-6);
    EXPECT_GE(r.num_cameras, 3);
    EXPECT_EQ(r.num_outliers, 0);
    EXPECT_FALSE(r.single_view());
  }
}

TEST(BodyPose, NoisyCornersStayNearTheNoiseFloor) {
  const testing::TestSequence s = testing::MakeTestSequence(4, 0.2, 2);
  for (int step = 0; step < 4; ++step) {
    const BodyPoseResult r =
        EstimateBodyPose(ObjectViews(s, step), {}, BodyPoseOptions());
    ASSERT_TRUE(r.ok) << r.failure;
    EXPECT_LT(RotationDistance(r.ref_from_body, s.box_from_object[step]) * kDeg, 0.1);
    EXPECT_LT(TranslationDistance(r.ref_from_body, s.box_from_object[step]), 2e-4);
    // 0.2 px per coordinate: corner RMS ~ 0.2 * sqrt(2).
    EXPECT_NEAR(r.rms_px, 0.2 * std::sqrt(2.0), 0.1);
    EXPECT_EQ(r.residuals.size(), static_cast<std::size_t>(4 * r.num_markers));
  }
}

TEST(BodyPose, OneCameraStillGivesAFlaggedPose) {
  const testing::TestSequence s = testing::MakeTestSequence(5, 0.2, 3, {3});
  for (int step = 0; step < 5; ++step) {
    const BodyPoseResult r =
        EstimateBodyPose(ObjectViews(s, step), {}, BodyPoseOptions());
    ASSERT_TRUE(r.ok) << r.failure;
    EXPECT_TRUE(r.single_view());
    EXPECT_LT(RotationDistance(r.ref_from_body, s.box_from_object[step]) * kDeg, 2.0);
    EXPECT_LT(TranslationDistance(r.ref_from_body, s.box_from_object[step]), 5e-3);
  }
}

TEST(BodyPose, SeenByNoCameraHasNoPose) {
  testing::TestSequence s = testing::MakeTestSequence(1, 0.2, 4, {});
  const BodyPoseResult r = EstimateBodyPose(ObjectViews(s, 0), {}, BodyPoseOptions());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failure, "seen by no camera");
  EXPECT_TRUE(r.ref_from_body.translation.allFinite());
}

TEST(BodyPose, AWrongGuessAndAMisdetectedCameraCannotWin) {
  testing::TestSequence s = testing::MakeTestSequence(1, 0.2, 5);
  std::vector<BodyView> views = ObjectViews(s, 0);
  // One camera's detections all displaced by 40 px: its PnP candidate is wrong.
  for (MarkerCorrespondence& c : views[0].markers) {
    for (auto& p : c.corners_px) p += Eigen::Vector2d(40.0, -25.0);
  }
  const Rigid3d wrong(
      Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitX())),
      Eigen::Vector3d(0.1, 0.0, 0.0));
  const BodyPoseResult r = EstimateBodyPose(views, {wrong}, BodyPoseOptions());
  ASSERT_TRUE(r.ok);
  EXPECT_LT(RotationDistance(r.ref_from_body, s.box_from_object[0]) * kDeg, 0.1);
  EXPECT_GE(r.num_outliers, static_cast<int>(views[0].markers.size()));
  EXPECT_GE(r.num_candidates, 4);
}

TEST(BodyPose, ScoreIsZeroAtTheTruthAndCappedElsewhere) {
  const testing::TestSequence s = testing::MakeTestSequence(1, 0.0, 6);
  const std::vector<BodyView> views = ObjectViews(s, 0);
  EXPECT_NEAR(ScoreBodyPose(views, s.box_from_object[0], 3.0), 0.0, 1e-12);
  int markers = 0;
  for (const BodyView& v : views) markers += static_cast<int>(v.markers.size());
  const Rigid3d far(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.0, 0.0, 5.0));
  EXPECT_DOUBLE_EQ(ScoreBodyPose(views, far, 3.0), 9.0 * markers);
}

TEST(BodyPose, OptionsAreChecked) {
  BodyPoseOptions options;
  options.huber_sigmas = 0.0;
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace hoikit
