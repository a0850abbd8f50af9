#include "hoikit/object_pose/keypoint_pose.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "hoikit/core/error.h"
#include "hoikit/metrics/pose_error.h"
#include "hoikit/object_pose/box_keypoints.h"
#include "hoikit/testing/cameras.h"
#include "hoikit/testing/keypoint_views.h"
#include "hoikit/testing/matchers.h"

namespace hoikit {
namespace {

using testing::KeypointTestCamera;
using testing::KeypointView;
using testing::KeypointViewOptions;
using testing::RandomKeypointView;

ObjectPose ToObjectPose(const Rigid3d& pose) {
  return {pose.RotationMatrix(), pose.translation};
}

bool IsRejectedAs(const KeypointPose& pose, int index, KeypointRejection reason) {
  return std::any_of(pose.rejected.begin(), pose.rejected.end(),
                     [&](const RejectedKeypoint& r) {
                       return r.index == index && r.reason == reason;
                     });
}

TEST(KeypointPose, ExactKeypointsGiveTheExactPose) {
  for (const Camera& camera : {KeypointTestCamera(), testing::WideFisheye()}) {
    std::mt19937 rng(3);
    KeypointViewOptions options;
    options.noise_px = 0.0;
    options.outliers = 0;
    for (int i = 0; i < 20; ++i) {
      const KeypointView view = RandomKeypointView(camera, options, rng);
      const KeypointPose pose = EstimateKeypointPose(
          camera, BoxKeypointsInObject(options.size_m), view.keypoints);
      ASSERT_TRUE(pose.ok()) << pose.message;
      EXPECT_THAT(pose.cam_from_object,
                  testing::IsNearRigid(view.cam_from_object, 1e-8, 1e-9));
      EXPECT_EQ(pose.used.size(), 9u);
      EXPECT_TRUE(pose.rejected.empty());
      EXPECT_FALSE(pose.ambiguous);
      EXPECT_LT(pose.rms_px, 1e-6);
    }
  }
}

// The bar of docs/handover.md: 2 px noise and one gross outlier (20-60 px, confidence
// 0.9) on 300 seeded views: mean ADD-S <= 2 % of the diameter, the outlier named as
// inconsistent, and the 1-sigma scalars covering the true errors in >= 60 % of views.
struct Accuracy {
  double mean_adds_fraction = 0.0;
  double outlier_named = 0.0;
  double rotation_covered = 0.0;
  double translation_covered = 0.0;
  int failures = 0;
};

Accuracy MeasureAccuracy(RobustLoss loss, std::uint32_t seed) {
  const Camera camera = KeypointTestCamera();
  KeypointViewOptions view_options;
  const ObjectModelPoints model(BoxSurfacePoints(view_options.size_m));
  const double diameter = ModelDiameter(model.points());
  KeypointPoseOptions options;
  options.loss = loss;
  std::mt19937 rng(seed);
  constexpr int kViews = 300;
  Accuracy a;
  for (int i = 0; i < kViews; ++i) {
    const KeypointView view = RandomKeypointView(camera, view_options, rng);
    const KeypointPose pose = EstimateKeypointPose(
        camera, BoxKeypointsInObject(view_options.size_m), view.keypoints, options);
    if (!pose.ok()) {
      ++a.failures;
      continue;
    }
    const ObjectPose est = ToObjectPose(pose.cam_from_object);
    const ObjectPose gt = ToObjectPose(view.cam_from_object);
    a.mean_adds_fraction += AddSError(est, gt, model) / diameter / kViews;
    a.outlier_named +=
        IsRejectedAs(pose, view.outliers[0], KeypointRejection::kInconsistent) ? 1.0 : 0.0;
    a.rotation_covered +=
        RotationErrorRad(est.rotation, gt.rotation) <= pose.rotation_sigma_rad ? 1.0 : 0.0;
    a.translation_covered +=
        TranslationError(est.translation, gt.translation) <= pose.translation_sigma_m
            ? 1.0
            : 0.0;
  }
  a.outlier_named /= kViews;
  a.rotation_covered /= kViews;
  a.translation_covered /= kViews;
  return a;
}

TEST(KeypointPose, TwoPixelNoiseAndOneGrossOutlierCauchy) {
  const Accuracy a = MeasureAccuracy(RobustLoss::kCauchy, 20);
  EXPECT_EQ(a.failures, 0);
  EXPECT_LE(a.mean_adds_fraction, 0.02);
  EXPECT_GE(a.outlier_named, 0.95);
  EXPECT_GE(a.rotation_covered, 0.60);
  EXPECT_GE(a.translation_covered, 0.60);
  RecordProperty("mean_adds_fraction", std::to_string(a.mean_adds_fraction));
  std::printf("cauchy: mean ADD-S %.4f of the diameter, outlier named %.3f, "
              "1-sigma covers rotation %.3f translation %.3f\n",
              a.mean_adds_fraction, a.outlier_named, a.rotation_covered,
              a.translation_covered);
}

TEST(KeypointPose, TwoPixelNoiseAndOneGrossOutlierHuber) {
  const Accuracy a = MeasureAccuracy(RobustLoss::kHuber, 21);
  EXPECT_EQ(a.failures, 0);
  EXPECT_LE(a.mean_adds_fraction, 0.02);
  EXPECT_GE(a.outlier_named, 0.95);
  EXPECT_GE(a.rotation_covered, 0.60);
  EXPECT_GE(a.translation_covered, 0.60);
  std::printf("huber: mean ADD-S %.4f of the diameter, outlier named %.3f, "
              "1-sigma covers rotation %.3f translation %.3f\n",
              a.mean_adds_fraction, a.outlier_named, a.rotation_covered,
              a.translation_covered);
}

TEST(KeypointPose, LowConfidenceAndNonFiniteKeypointsAreRejectedWithTheirReason) {
  const Camera camera = KeypointTestCamera();
  std::mt19937 rng(5);
  KeypointViewOptions view_options;
  view_options.noise_px = 0.5;
  view_options.outliers = 0;
  KeypointView view = RandomKeypointView(camera, view_options, rng);
  view.keypoints[2].confidence = 0.1;
  view.keypoints[6].confidence = 0.0;
  view.keypoints[7].pixel.x() = std::nan("");
  const KeypointPose pose = EstimateKeypointPose(
      camera, BoxKeypointsInObject(view_options.size_m), view.keypoints);
  ASSERT_TRUE(pose.ok()) << pose.message;
  EXPECT_TRUE(IsRejectedAs(pose, 2, KeypointRejection::kLowConfidence));
  EXPECT_TRUE(IsRejectedAs(pose, 6, KeypointRejection::kLowConfidence));
  EXPECT_TRUE(IsRejectedAs(pose, 7, KeypointRejection::kNotFinite));
  EXPECT_EQ(pose.used, (std::vector<int>{0, 1, 3, 4, 5, 8}));
  EXPECT_THAT(pose.cam_from_object,
              testing::IsNearRigid(view.cam_from_object, testing::Degrees(3.0), 0.02));
}

TEST(KeypointPose, TooFewKeypointsSaysHowMany) {
  const Camera camera = KeypointTestCamera();
  std::mt19937 rng(6);
  KeypointView view = RandomKeypointView(camera, {}, rng);
  for (int i = 0; i < 5; ++i) view.keypoints[i].confidence = 0.0;
  const KeypointPose pose =
      EstimateKeypointPose(camera, BoxKeypointsInObject({0.1, 0.12, 0.1}), view.keypoints);
  EXPECT_EQ(pose.status, KeypointPoseStatus::kTooFewKeypoints);
  EXPECT_THAT(pose.message, ::testing::HasSubstr("4 of 9 keypoints usable"));
  EXPECT_EQ(pose.rejected.size(), 5u);
}

// A flat object (a 20 x 15 cm card, 2 mm thick) 3 m away (about 60 px wide), tilted
// 10-20 degrees, 1 px noise:
// its keypoints are near-coplanar and the mirrored tilt fits almost as well. The
// estimate reports "planar", and when it reports "ambiguous" the truth is near one of
// the two minima (at this size, often the alternative). A 10 x 12 x 10 cm box at the same distance is never ambiguous.
TEST(KeypointPose, FlatObjectsAtADistanceAreReportedAmbiguous) {
  const Camera camera = KeypointTestCamera();
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto view_of = [&](const Eigen::Vector3d& size, double tilt) {
    const Eigen::Vector3d axis =
        Eigen::Vector3d(normal(rng), normal(rng), 0.0).normalized();
    const Rigid3d cam_from_object(
        Eigen::Quaterniond(Eigen::AngleAxisd(tilt, axis)).toRotationMatrix(),
        Eigen::Vector3d(0.02, -0.01, 3.0));
    std::vector<ObjectKeypoint> keypoints;
    for (const Eigen::Vector3d& p : BoxKeypointsInObject(size)) {
      keypoints.push_back(
          {camera.ImgFromCam(cam_from_object * p) + 1.0 * Eigen::Vector2d(normal(rng), normal(rng)),
           1.0});
    }
    return std::make_pair(cam_from_object, keypoints);
  };
  int ambiguous = 0, truth_found = 0, alternative_nearer = 0;
  constexpr int kViews = 40;
  KeypointPoseOptions options;
  options.sigma_px = 1.0;
  for (int i = 0; i < kViews; ++i) {
    const Eigen::Vector3d card(0.20, 0.15, 0.002);
    const auto [truth, keypoints] =
        view_of(card, testing::Degrees(testing::Uniform(rng, 10.0, 20.0)));
    const KeypointPose pose =
        EstimateKeypointPose(camera, BoxKeypointsInObject(card), keypoints, options);
    ASSERT_TRUE(pose.ok()) << pose.message;
    EXPECT_TRUE(pose.planar);
    if (!pose.ambiguous) continue;
    ++ambiguous;
    ASSERT_TRUE(pose.alternative.has_value());
    const double best = RotationDistance(pose.cam_from_object, truth);
    const double other = RotationDistance(*pose.alternative, truth);
    if (std::min(best, other) < 3.0 * pose.rotation_sigma_rad) ++truth_found;
    if (other < best) ++alternative_nearer;
  }
  EXPECT_GE(ambiguous, kViews / 2);
  // The truth lies within 3 sigma of one of the two minima, and often it is the
  // alternative's: that is what reporting it is for.
  EXPECT_GE(truth_found, 0.9 * ambiguous);
  EXPECT_GE(alternative_nearer, 3);

  for (int i = 0; i < kViews; ++i) {
    const Eigen::Vector3d box(0.10, 0.12, 0.10);
    const auto [truth, keypoints] =
        view_of(box, testing::Degrees(testing::Uniform(rng, 10.0, 20.0)));
    const KeypointPose pose =
        EstimateKeypointPose(camera, BoxKeypointsInObject(box), keypoints, options);
    ASSERT_TRUE(pose.ok()) << pose.message;
    EXPECT_FALSE(pose.planar);
    EXPECT_FALSE(pose.ambiguous);
  }
}

TEST(KeypointPoseOptions, CheckNamesTheField) {
  KeypointPoseOptions options;
  options.sigma_px = 0.0;
  try {
    options.Check();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.message(), ::testing::HasSubstr("sigma_px"));
  }
  options = {};
  options.min_keypoints = 3;
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace hoikit
