#include "hoikit/tracking/body_pose.h"

#include <gtest/gtest.h>

#include <numbers>

#include "hoikit/core/angles.h"
#include "hoikit/core/error.h"
#include "hoikit/testing/marker_box.h"
#include "hoikit/testing/matchers.h"
#include "hoikit/tracking/body_views.h"

namespace hoikit {
namespace {


std::vector<BodyView> ObjectViews(const testing::TestSequence& s, int step) {
  return MakeBodyViews(s.rig, s.steps[step], s.object_markers, Rigid3d());
}

TEST(BodyPose, ExactObservationsGiveTheExactPose) {
  const testing::TestSequence s = testing::MakeTestSequence(3, 0.0, 1);
  for (int step = 0; step < 3; ++step) {
    const BodyPoseResult r =
        EstimateBodyPose(ObjectViews(s, step), {}, BodyPoseOptions());
    ASSERT_TRUE(r.ok) << r.failure;
    EXPECT_THAT(r.ref_from_body, testing::IsNearRigid(s.box_from_object[step], 1e-8, 1e-9));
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
    EXPECT_THAT(r.ref_from_body, testing::IsNearRigid(s.box_from_object[step],
                                                      testing::Degrees(0.1), 2e-4));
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
    EXPECT_THAT(r.ref_from_body, testing::IsNearRigid(s.box_from_object[step],
                                                      testing::Degrees(2.0), 5e-3));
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
  EXPECT_LT(RotationDistance(r.ref_from_body, s.box_from_object[0]) * kDegreesPerRadian, 0.1);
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

// The covariance's 1-sigma predicts the scatter of the pose over noise draws (the
// corner noise matching the model's default sigma, so the prediction is exact in
// expectation).
TEST(BodyPose, CovariancePredictsTheErrorScatter) {
  BodyPoseOptions options;
  options.corner_sigma_floor_px = 0.0;
  options.default_corner_sigma_px = 0.3;
  double rot_sq = 0.0, trans_sq = 0.0, rot_sigma_sq = 0.0, trans_sigma_sq = 0.0;
  const int draws = 40;
  for (int seed = 0; seed < draws; ++seed) {
    const testing::TestSequence s = testing::MakeTestSequence(1, 0.3, 100 + seed);
    const BodyPoseResult r = EstimateBodyPose(ObjectViews(s, 0), {}, options);
    ASSERT_TRUE(r.ok && r.has_covariance());
    rot_sq += std::pow(RotationDistance(r.ref_from_body, s.box_from_object[0]) * kDegreesPerRadian, 2);
    trans_sq +=
        std::pow(TranslationDistance(r.ref_from_body, s.box_from_object[0]) * 1e3, 2);
    rot_sigma_sq += std::pow(r.rot_sigma_deg(), 2);
    trans_sigma_sq += std::pow(r.trans_sigma_mm(), 2);
  }
  // RMS error over the draws against the RMS predicted sigma: within 40 % (40 draws
  // of a 3-dof chi distribution scatter by ~13 %).
  EXPECT_NEAR(std::sqrt(rot_sq / rot_sigma_sq), 1.0, 0.4);
  EXPECT_NEAR(std::sqrt(trans_sq / trans_sigma_sq), 1.0, 0.4);
}

// One corner pulled by 3 px (an occluder near it) is left out; its marker's other
// corners still count, and the pose stays at the clean one.
TEST(BodyPose, APulledCornerIsLeftOutNotItsMarker) {
  const testing::TestSequence s = testing::MakeTestSequence(1, 0.1, 7);
  BodyPoseOptions options;
  options.default_corner_sigma_px = 0.1;
  std::vector<BodyView> views = ObjectViews(s, 0);
  const BodyPoseResult clean = EstimateBodyPose(views, {}, options);
  ASSERT_TRUE(clean.ok);
  EXPECT_EQ(clean.num_corner_outliers, 0);
  views[0].markers[0].corners_px[2] += Eigen::Vector2d(2.1, -2.1);
  const BodyPoseResult r = EstimateBodyPose(views, {}, options);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.num_corner_outliers, 1);
  EXPECT_EQ(r.num_markers, clean.num_markers);
  EXPECT_FALSE(r.corner_inlier[0][0][2]);
  EXPECT_LT(RotationDistance(r.ref_from_body, clean.ref_from_body) * kDegreesPerRadian, 0.005);
}

// Markers seen beyond max_obliquity_deg are left out (unless nothing else is left).
TEST(BodyPose, ObliqueMarkersAreLeftOut) {
  // Step 1 of 8: the object turned by 45 deg, its faces at ~45 deg to the cameras.
  const testing::TestSequence s = testing::MakeTestSequence(8, 0.1, 8);
  const std::vector<BodyView> views = ObjectViews(s, 1);
  BodyPoseOptions options;
  options.max_obliquity_deg = 90.0;
  const BodyPoseResult all = EstimateBodyPose(views, {}, options);
  ASSERT_TRUE(all.ok);
  EXPECT_EQ(all.num_oblique, 0);
  options.max_obliquity_deg = 40.0;
  const BodyPoseResult strict = EstimateBodyPose(views, {}, options);
  ASSERT_TRUE(strict.ok);
  EXPECT_GT(strict.num_oblique, 0);
  EXPECT_EQ(strict.num_markers + strict.num_oblique, all.num_markers);
  EXPECT_LT(RotationDistance(strict.ref_from_body, s.box_from_object[1]) * kDegreesPerRadian, 0.2);
  options.max_obliquity_deg = 1.0;  // every marker is oblique: all kept
  const BodyPoseResult none_left = EstimateBodyPose(views, {}, options);
  ASSERT_TRUE(none_left.ok);
  EXPECT_EQ(none_left.num_oblique, 0);
}

TEST(BodyPose, OptionsAreChecked) {
  BodyPoseOptions options;
  options.huber_sigmas = 0.0;
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace hoikit
