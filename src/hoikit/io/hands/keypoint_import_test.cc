#include "hoikit/io/hands/keypoint_import.h"

#include <gtest/gtest.h>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

using nlohmann::json;

KeypointImportOptions Options(const std::string& camera, int width = 0, int height = 0,
                              std::optional<HandSide> side = std::nullopt) {
  KeypointImportOptions options;
  options.camera = camera;
  options.image_width = width;
  options.image_height = height;
  options.side = side;
  return options;
}

JsonDocuments One(const json& value, std::optional<std::int64_t> frame = std::nullopt) {
  JsonDocuments documents;
  documents.documents.push_back({value, "test", frame});
  return documents;
}

json Flat(double x0, double c) {
  json flat = json::array();
  for (int k = 0; k < 21; ++k) {
    flat.push_back(x0 + k);
    flat.push_back(2.0 * k);
    flat.push_back(k == 5 ? 0.0 : c);  // keypoint 5 not detected
  }
  return flat;
}

TEST(KeypointImportTest, OpenPoseKeepsHandsApartAndMissingKeypoints) {
  json person;
  person["hand_left_keypoints_2d"] = Flat(100, 0.7);
  person["hand_right_keypoints_2d"] = json::array();
  json second;
  second["hand_right_keypoints_2d"] = Flat(500, 0.9);
  const KeypointImport out = ImportKeypoints(One({{"people", {person, second}}}, 12),
                                             KeypointFormat::kOpenPose, Options("c0"));
  ASSERT_EQ(out.frames.size(), 1u);
  EXPECT_EQ(out.frames[0].frame, 12);
  ASSERT_EQ(out.frames[0].hands.size(), 2u);
  const HandDetection& left = out.frames[0].hands[0];
  EXPECT_EQ(left.side, HandSide::kLeft);
  EXPECT_DOUBLE_EQ(left.keypoints[3].pixel.x(), 103.0);
  EXPECT_DOUBLE_EQ(left.keypoints[3].pixel.y(), 6.0);
  EXPECT_EQ(left.keypoints[5].score, 0.0);
  EXPECT_NEAR(left.score, 0.7, 1e-12);
  EXPECT_EQ(out.frames[0].hands[1].side, HandSide::kRight);
  EXPECT_DOUBLE_EQ(out.frames[0].hands[1].keypoints[0].pixel.x(), 500.0);
}

TEST(KeypointImportTest, MediaPipeTasksAndSolutionsFormsGivePixels) {
  json landmarks = json::array();
  for (int k = 0; k < 21; ++k) landmarks.push_back({{"x", 0.5}, {"y", 0.25}, {"z", 0.0}});
  const json tasks = {{"frame", 4},
                      {"timestamp_ms", 133},
                      {"hand_landmarks", {landmarks}},
                      {"handedness", {{{{"category_name", "Left"}, {"score", 0.9}}}}}};
  const json solutions = {
      {"multi_hand_landmarks", {{{"landmark", landmarks}}}},
      {"multi_handedness",
       {{{"classification", {{{"label", "Right"}, {"score", 0.8}}}}}}}};
  KeypointImportOptions options = Options("c", 640, 480);
  const KeypointImport a =
      ImportKeypoints(One(tasks), KeypointFormat::kMediaPipe, options);
  ASSERT_EQ(a.frames.size(), 1u);
  EXPECT_EQ(a.frames[0].frame, 4);
  EXPECT_TRUE(a.has_time);
  EXPECT_DOUBLE_EQ(a.frames[0].t, 0.133);
  EXPECT_EQ(a.frames[0].hands[0].side, HandSide::kLeft);
  EXPECT_DOUBLE_EQ(a.frames[0].hands[0].keypoints[7].pixel.x(), 319.5);
  EXPECT_DOUBLE_EQ(a.frames[0].hands[0].keypoints[7].pixel.y(), 119.5);
  options.swap_handedness = true;
  const KeypointImport b =
      ImportKeypoints(One(solutions, 9), KeypointFormat::kMediaPipe, options);
  ASSERT_EQ(b.frames.size(), 1u);
  EXPECT_EQ(b.frames[0].frame, 9);
  EXPECT_EQ(b.frames[0].hands[0].side, HandSide::kLeft);  // "Right", swapped
  options.image_width = 0;
  EXPECT_THROW(ImportKeypoints(One(tasks), KeypointFormat::kMediaPipe, options), Error);
}

TEST(KeypointImportTest, KeypointsOutsideTheImageAreKeptAsNotDetected) {
  // A hand half out of the frame: MediaPipe extrapolates landmarks beyond [0, 1].
  json landmarks = json::array();
  for (int k = 0; k < 21; ++k) {
    landmarks.push_back({{"x", -0.2 + 0.05 * k}, {"y", k == 20 ? 1.1 : 0.5}, {"z", 0.0}});
  }
  const json tasks = {{"hand_landmarks", {landmarks}},
                      {"handedness", {{{{"category_name", "Left"}, {"score", 0.9}}}}}};
  const KeypointImport out =
      ImportKeypoints(One(tasks, 0), KeypointFormat::kMediaPipe, Options("c", 640, 480));
  ASSERT_EQ(out.frames.size(), 1u);
  ASSERT_EQ(out.frames[0].hands.size(), 1u);
  const HandDetection& hand = out.frames[0].hands[0];
  // x = (-0.2 + 0.05 k) * 640 - 0.5 < -0.5 for k = 0..3; k = 20 has y beyond 480.
  for (int k = 0; k < 21; ++k) {
    const bool outside = k < 4 || k == 20;
    EXPECT_EQ(hand.keypoints[k].score == 0.0, outside) << k;
    EXPECT_GE(hand.keypoints[k].pixel.x(), -0.5);
    EXPECT_LE(hand.keypoints[k].pixel.y(), 479.5);
  }
  EXPECT_EQ(out.num_outside_image, 5);
}

TEST(KeypointImportTest, CocoWholeBodyAnnotationsAndMmposeInstances) {
  const json coco = {{"annotations",
                      {{{"image_id", 3},
                        {"lefthand_kpts", Flat(10, 2)},
                        {"righthand_kpts", Flat(0, 0)}}}}};
  const KeypointImport a = ImportKeypoints(One(coco), KeypointFormat::kCocoWholeBody, {});
  ASSERT_EQ(a.frames.size(), 1u);
  EXPECT_EQ(a.frames[0].frame, 3);
  ASSERT_EQ(a.frames[0].hands.size(), 1u);  // the right hand has no labelled keypoint
  EXPECT_EQ(a.frames[0].hands[0].keypoints[0].score, 1.0);

  json keypoints = json::array(), scores = json::array();
  for (int k = 0; k < 133; ++k) {
    keypoints.push_back({k, 1000 - k});
    scores.push_back(k >= 112 ? 0.6 : 0.3);
  }
  const json video = {
      {{"frame_id", 5},
       {"instances", {{{"keypoints", keypoints}, {"keypoint_scores", scores}}}}}};
  const KeypointImport b =
      ImportKeypoints(One(video), KeypointFormat::kCocoWholeBody, {});
  ASSERT_EQ(b.frames.size(), 1u);
  ASSERT_EQ(b.frames[0].hands.size(), 2u);
  EXPECT_EQ(b.frames[0].hands[0].side, HandSide::kLeft);
  EXPECT_DOUBLE_EQ(b.frames[0].hands[0].keypoints[0].pixel.x(), 91.0);
  EXPECT_DOUBLE_EQ(b.frames[0].hands[1].keypoints[20].pixel.x(), 132.0);
  EXPECT_NEAR(b.frames[0].hands[1].score, 0.6, 1e-12);

  json hand_keypoints = json::array(), hand_scores = json::array();
  for (int k = 0; k < 21; ++k) {
    hand_keypoints.push_back({k, k});
    hand_scores.push_back(0.5);
  }
  const json single =
      json::array({{{"keypoints", hand_keypoints}, {"keypoint_scores", hand_scores}}});
  EXPECT_THROW(ImportKeypoints(One(single, 8), KeypointFormat::kCocoWholeBody, {}),
               Error);
  const KeypointImport c = ImportKeypoints(One(single, 8), KeypointFormat::kCocoWholeBody,
                                           Options("", 0, 0, HandSide::kRight));
  ASSERT_EQ(c.frames.size(), 1u);
  EXPECT_EQ(c.frames[0].frame, 8);
  EXPECT_EQ(c.frames[0].hands[0].side, HandSide::kRight);
}

TEST(KeypointImportTest, BrokenRecordsAreSkippedWithAReason) {
  const json bad = {{"people", {{{"hand_left_keypoints_2d", {1, 2, 3}}}}}};
  const KeypointImport out = ImportKeypoints(One(bad, 1), KeypointFormat::kOpenPose, {});
  ASSERT_EQ(out.skipped.size(), 1u);
  EXPECT_NE(out.skipped[0].message.find("21"), std::string::npos);
}

}  // namespace
}  // namespace hoikit
