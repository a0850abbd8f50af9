// The whole detector on real photographs (tests/data/hands, from Debian's opencv-doc):
// a person's left hand, palm to the camera, fingers pointing right.
#include "hoikit/detect/hand_tracker.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "hoikit/core/error.h"
#include "hoikit/testing/hand_models.h"

namespace hoikit {
namespace {

cv::Mat ReadPhoto(const char* name) {
  cv::Mat img = cv::imread(testing::HandPhoto(name).string());
  EXPECT_FALSE(img.empty()) << testing::HandPhoto(name);
  return img;
}

HandTrackerOptions StaticOptions(ModelComplexity complexity = ModelComplexity::kFull) {
  HandTrackerOptions options;
  options.complexity = complexity;
  options.track = false;
  return options;
}

double HandSize(const HandDetection& h) {
  return (h.keypoints[kWrist].pixel - h.keypoints[kMiddleTip].pixel).norm();
}

TEST(HandTracker, MissingModelsSayHowToCreateThem) {
  HandTrackerOptions options;
  options.models_dir = "/nonexistent/models";
  try {
    HandTracker tracker(options);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(e.hint().find("make models"), std::string::npos) << e.hint();
    EXPECT_EQ(e.where().file, "/nonexistent/models/palm_detection_full.onnx");
  }
}

// Fingertips and wrist of left_palm_a.jpg, placed by eye on the photograph (pixels).
struct Annotated {
  int keypoint;
  Eigen::Vector2d pixel;
};
const Annotated kPalmAJoints[] = {
    {kThumbTip, {248, 18}}, {kIndexTip, {482, 137}}, {kMiddleTip, {536, 258}},
    {kRingTip, {512, 324}}, {kPinkyTip, {428, 437}}, {kMiddleMcp, {290, 252}},
};

TEST(HandTracker, LandmarksOfARealLeftPalmLandOnItsJoints) {
  HOIKIT_SKIP_WITHOUT_MODELS();
  for (ModelComplexity complexity : {ModelComplexity::kFull, ModelComplexity::kLite}) {
    HandTracker tracker(StaticOptions(complexity));
    const auto hands = tracker.Process(ReadPhoto("left_palm_a.jpg"));
    ASSERT_EQ(hands.size(), 1u);
    const HandDetection& h = hands[0];
    EXPECT_EQ(h.side, HandSide::kLeft);
    EXPECT_GT(h.score, 0.9);
    for (const Annotated& a : kPalmAJoints) {
      EXPECT_LT((h.keypoints[a.keypoint].pixel - a.pixel).norm(), 20.0)
          << HandKeypointName(a.keypoint) << " at "
          << h.keypoints[a.keypoint].pixel.transpose() << " ("
          << ModelComplexityName(complexity) << ")";
    }
    // Each finger runs away from the wrist: MCP, PIP, DIP, tip ever farther.
    for (int f = 0; f < 5; ++f) {
      double last = 0.0;
      for (int j = 1; j <= 4; ++j) {
        const double d =
            (h.keypoints[4 * f + j].pixel - h.keypoints[kWrist].pixel).norm();
        EXPECT_GT(d, last) << "finger " << f << " joint " << j;
        last = d;
      }
    }
    ASSERT_TRUE(h.world.has_value());
    // World landmarks in metres: wrist to middle fingertip of an adult hand.
    const double length = ((*h.world)[kMiddleTip] - (*h.world)[kWrist]).norm();
    EXPECT_GT(length, 0.12);
    EXPECT_LT(length, 0.25);
  }
}

TEST(HandTracker, RotatedAndMirroredPhotoGivesTheCorrespondingLandmarks) {
  HOIKIT_SKIP_WITHOUT_MODELS();
  HandTracker tracker(StaticOptions());
  const cv::Mat img = ReadPhoto("left_palm_b.jpg");
  const auto base = tracker.Process(img);
  ASSERT_EQ(base.size(), 1u);
  const double tol = 0.03 * HandSize(base[0]);

  cv::Mat rotated, mirrored;
  cv::rotate(img, rotated, cv::ROTATE_90_CLOCKWISE);  // (x, y) -> (H - 1 - y, x)
  cv::flip(img, mirrored, 1);                         // (x, y) -> (W - 1 - x, y)
  const auto r = tracker.Process(rotated);
  const auto m = tracker.Process(mirrored);
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(r[0].side, HandSide::kLeft);   // turning the camera keeps the hand
  EXPECT_EQ(m[0].side, HandSide::kRight);  // a mirror image shows a right hand
  for (int i = 0; i < kNumHandKeypoints; ++i) {
    const Eigen::Vector2d p = base[0].keypoints[i].pixel;
    const Eigen::Vector2d p_rot(img.rows - 1 - p.y(), p.x());
    const Eigen::Vector2d p_mir(img.cols - 1 - p.x(), p.y());
    EXPECT_LT((r[0].keypoints[i].pixel - p_rot).norm(), tol) << HandKeypointName(i);
    EXPECT_LT((m[0].keypoints[i].pixel - p_mir).norm(), tol) << HandKeypointName(i);
  }
}

TEST(HandTracker, TwoHandsSideBySideAreTwoDetectionsWithTheirSides) {
  HOIKIT_SKIP_WITHOUT_MODELS();
  HandTracker tracker(StaticOptions());
  // The photograph and its mirror image side by side: a left and a right hand.
  const cv::Mat img = ReadPhoto("left_palm_a.jpg");
  cv::Mat mirrored, both;
  cv::flip(img, mirrored, 1);
  cv::hconcat(mirrored, img, both);
  const auto hands = tracker.Process(both);
  ASSERT_EQ(hands.size(), 2u);
  const HandDetection& a =
      hands[0].keypoints[kMiddleMcp].pixel.x() < img.cols ? hands[0] : hands[1];
  const HandDetection& b = &a == &hands[0] ? hands[1] : hands[0];
  EXPECT_EQ(a.side, HandSide::kRight);  // the mirror image, on the left half
  EXPECT_EQ(b.side, HandSide::kLeft);
  EXPECT_GT(b.keypoints[kMiddleMcp].pixel.x(), img.cols);
  // At most one hand when asked for one.
  HandTrackerOptions one = StaticOptions();
  one.max_hands = 1;
  HandTracker single(one);
  EXPECT_EQ(single.Process(both).size(), 1u);
}

TEST(HandTracker, NoHandInAPhotoOfABuilding) {
  HOIKIT_SKIP_WITHOUT_MODELS();
  HandTracker tracker(StaticOptions());
  EXPECT_TRUE(tracker.Process(ReadPhoto("no_hand_home.jpg")).empty());
  EXPECT_TRUE(tracker.last_frame_stats().ran_palm_detector);
  // A blank frame neither.
  EXPECT_TRUE(tracker.Process(cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(128))).empty());
}

TEST(HandTracker, TrackingFollowsAMovingHandWithoutThePalmDetector) {
  HOIKIT_SKIP_WITHOUT_MODELS();
  HandTrackerOptions options;
  options.max_hands = 1;
  HandTracker tracker(options);
  const cv::Mat img = ReadPhoto("left_palm_a.jpg");
  std::optional<Eigen::Vector2d> first_wrist_mcp;
  for (int frame = 0; frame < 8; ++frame) {
    // The hand moves 6 px left and 3 px down per frame.
    const Eigen::Vector2d shift(-6.0 * frame, 3.0 * frame);
    cv::Mat moved;
    const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, shift.x(), 0, 1, shift.y());
    cv::warpAffine(img, moved, m, img.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    const auto hands = tracker.Process(moved);
    ASSERT_EQ(hands.size(), 1u) << frame;
    EXPECT_EQ(tracker.last_frame_stats().ran_palm_detector, frame == 0) << frame;
    EXPECT_EQ(tracker.last_frame_stats().tracked_hands, frame == 0 ? 0 : 1) << frame;
    const Eigen::Vector2d mcp = hands[0].keypoints[kMiddleMcp].pixel - shift;
    if (!first_wrist_mcp) first_wrist_mcp = mcp;
    EXPECT_LT((mcp - *first_wrist_mcp).norm(), 6.0) << frame;
  }
}

TEST(HandTracker, AHandLeavingTheFrameIsDroppedAndFoundAgain) {
  HOIKIT_SKIP_WITHOUT_MODELS();
  HandTrackerOptions options;
  options.max_hands = 1;
  HandTracker tracker(options);
  const cv::Mat hand = ReadPhoto("left_palm_a.jpg");
  const cv::Mat empty = ReadPhoto("no_hand_home.jpg");
  cv::Mat empty_resized;
  cv::resize(empty, empty_resized, hand.size());
  EXPECT_EQ(tracker.Process(hand).size(), 1u);
  EXPECT_TRUE(tracker.Process(empty_resized).empty());
  EXPECT_FALSE(tracker.last_frame_stats().ran_palm_detector);  // tried the tracked crop
  EXPECT_TRUE(tracker.Process(empty_resized).empty());
  EXPECT_TRUE(tracker.last_frame_stats().ran_palm_detector);  // lost: searching again
  EXPECT_EQ(tracker.Process(hand).size(), 1u);
}

TEST(HandTracker, KeypointsOutOfViewStayInTheImageWithScoreZero) {
  HOIKIT_SKIP_WITHOUT_MODELS();
  HandTracker tracker(StaticOptions());
  // The photograph's left 120 columns cut away: the wrist is out of view.
  const cv::Mat img = ReadPhoto("left_palm_a.jpg");
  const cv::Mat cut = img(cv::Rect(120, 0, img.cols - 120, img.rows)).clone();
  const auto hands = tracker.Process(cut);
  ASSERT_EQ(hands.size(), 1u);
  int out_of_view = 0;
  for (const Keypoint2D& k : hands[0].keypoints) {
    EXPECT_GE(k.pixel.x(), 0.0);
    EXPECT_GE(k.pixel.y(), 0.0);
    EXPECT_LE(k.pixel.x(), cut.cols - 1.0);
    EXPECT_LE(k.pixel.y(), cut.rows - 1.0);
    if (k.score == 0.0) ++out_of_view;
  }
  EXPECT_EQ(hands[0].keypoints[kWrist].score, 0.0);
  EXPECT_EQ(hands[0].keypoints[kWrist].pixel.x(), 0.0);
  EXPECT_GT(hands[0].keypoints[kMiddleTip].score, 0.5);
  EXPECT_LT(out_of_view, 6);
}

TEST(HandTrackerOptions, CheckNamesTheField) {
  HandTrackerOptions options;
  options.max_hands = 0;
  EXPECT_THROW(options.Check(), Error);
  options = {};
  options.search_interval = 0;
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace hoikit
