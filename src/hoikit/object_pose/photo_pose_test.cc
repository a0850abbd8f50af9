// Objectron's detector, cup box model and the keypoint pose on real photographs
// (tests/data/objects/README.md): the espresso cup is found where a person sees it and
// lifted to a pose in front of the camera; photos without a cup give no cup.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "hoikit/detect/box_tracker.h"
#include "hoikit/object_pose/box_keypoints.h"
#include "hoikit/object_pose/keypoint_pose.h"
#include "hoikit/object_pose/object_classes.h"
#include "hoikit/testing/object_models.h"

namespace hoikit {
namespace {

cv::Mat ReadRgb(const std::filesystem::path& path) {
  cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_COLOR);
  EXPECT_FALSE(bgr.empty()) << path;
  cv::Mat rgb;
  if (!bgr.empty()) cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

BoxTrackerOptions StillImages() {
  BoxTrackerOptions options;
  options.track = false;
  return options;
}

TEST(ObjectPhotos, TheEspressoCupIsFoundAndLifted) {
  HOIKIT_SKIP_WITHOUT_OBJECT_MODELS();
  const cv::Mat rgb = ReadRgb(testing::TestPhoto("objects", "coffee_300x200.jpg"));
  ASSERT_FALSE(rgb.empty());
  BoxTracker tracker(StillImages());
  const BoxTrackerFrame frame = tracker.Process(rgb);
  ASSERT_FALSE(frame.boxes.empty());
  // The best box is the cup: a person puts it at x 88..210, y 10..160 of the 300x200
  // photo (the cup with its handle, without the saucer).
  const ObjectBox& cup = frame.boxes[0];
  EXPECT_EQ(OidV4ClassNames()[cup.class_id], "Coffee cup");
  EXPECT_GE(cup.score, 0.5);
  EXPECT_NEAR(cup.center.x(), 149, 15);
  EXPECT_NEAR(cup.center.y(), 85, 15);
  EXPECT_NEAR(cup.size.x(), 122, 25);
  EXPECT_NEAR(cup.size.y(), 150, 25);
  ASSERT_TRUE(frame.object.has_value());
  EXPECT_GE(frame.object->presence, 0.5);
  // The box centre keypoint lies on the cup.
  EXPECT_NEAR(frame.object->image[0].x(), cup.center.x(), 0.2 * cup.size.x());
  EXPECT_NEAR(frame.object->image[0].y(), cup.center.y(), 0.2 * cup.size.y());

  // Lifted with a cup's size and an assumed 60° horizontal field of view.
  const double f = 0.5 * rgb.cols / std::tan(30.0 * M_PI / 180.0);
  const Camera camera = Camera::Pinhole(CameraModel::kOpenCV, rgb.cols, rgb.rows, f, f,
                                        0.5 * rgb.cols - 0.5, 0.5 * rgb.rows - 0.5);
  const KeypointPose pose = EstimateKeypointPose(
      camera, BoxKeypointsInObject(DefaultObjectClasses().at("cup")),
      KeypointsWithPresence(frame.object->image, frame.object->presence));
  ASSERT_TRUE(pose.ok()) << pose.message;
  const double depth = pose.cam_from_object.translation.z();
  EXPECT_GT(depth, 0.1);  // a cup of 8.5 cm filling 40 % of the view: ~0.2 m away
  EXPECT_LT(depth, 0.5);
  EXPECT_LT(pose.rms_px, 0.05 * cup.size.norm());  // a box the 9 points agree with
  RecordProperty("depth_m", std::to_string(depth));
  RecordProperty("rms_px", std::to_string(pose.rms_px));
}

TEST(ObjectPhotos, PhotosWithoutACupGiveNone) {
  HOIKIT_SKIP_WITHOUT_OBJECT_MODELS();
  BoxTracker tracker(StillImages());
  for (const auto& path : {testing::TestPhoto("objects", "chelsea_226x150.jpg"),
                           testing::TestPhoto("hands", "no_hand_home.jpg")}) {
    const cv::Mat rgb = ReadRgb(path);
    ASSERT_FALSE(rgb.empty());
    const BoxTrackerFrame frame = tracker.Process(rgb);
    EXPECT_FALSE(frame.object.has_value()) << path;
    for (const ObjectBox& b : frame.boxes) {
      const auto name = OidV4ClassNames()[b.class_id];
      EXPECT_TRUE(name != "Mug" && name != "Coffee cup") << path << ": " << name;
    }
  }
  // The cat is found as a cat.
  const BoxTrackerFrame cat =
      tracker.Process(ReadRgb(testing::TestPhoto("objects", "chelsea_226x150.jpg")));
  ASSERT_FALSE(cat.boxes.empty());
  EXPECT_EQ(OidV4ClassNames()[cat.boxes[0].class_id], "Cat");
}

// Video: the photograph shifted 3 px right per frame. After the first frame the crop
// follows the keypoints and the detector does not run; the keypoints move with the cup.
TEST(ObjectPhotos, AMovingCupIsTrackedWithoutTheDetector) {
  HOIKIT_SKIP_WITHOUT_OBJECT_MODELS();
  const cv::Mat rgb = ReadRgb(testing::TestPhoto("objects", "coffee_300x200.jpg"));
  ASSERT_FALSE(rgb.empty());
  BoxTracker tracker{BoxTrackerOptions{}};
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  constexpr int kFrames = 4;
  for (int f = 0; f < kFrames; ++f) {
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, 3.0 * f, 0, 1, 0);
    cv::Mat moved;
    cv::warpAffine(rgb, moved, shift, rgb.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    const BoxTrackerFrame frame = tracker.Process(moved);
    ASSERT_TRUE(frame.object.has_value()) << f;
    EXPECT_EQ(frame.ran_detector, f == 0) << f;
    EXPECT_EQ(frame.tracked, f > 0) << f;
    if (f == 0) first = frame.object->image[0];
    if (f == kFrames - 1) {
      const Eigen::Vector2d moved_by = frame.object->image[0] - first;
      EXPECT_NEAR(moved_by.x(), 3.0 * f, 3.0);
      EXPECT_NEAR(moved_by.y(), 0.0, 3.0);
    }
  }
}

}  // namespace
}  // namespace hoikit
