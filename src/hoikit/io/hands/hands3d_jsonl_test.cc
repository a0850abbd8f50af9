// The 3D keypoint JSON lines read back: points, missing points, per-camera validity;
// a malformed line is bad input naming the file, line and key.
#include "hoikit/io/hands/hands3d_jsonl.h"

#include <gtest/gtest.h>

#include <fstream>

#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

// One line of one right hand: keypoint k at (k mm, 0, 0.5 m) seen by 2 views, keypoint
// 3 missing; cam00 kept every keypoint but 3, cam01 only keypoint 0.
std::string Line() {
  std::string points, cam00, cam01;
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    const std::string sep = k == 0 ? "" : ", ";
    points +=
        sep + (k == 3 ? "null" : "[" + std::to_string(0.001 * k) + ", 0, 0.5, 1.5, 2]");
    cam00 += sep + (k == 3 ? "0" : "1");
    cam01 += sep + (k == 0 ? "1" : "0");
  }
  return "{\"frame\": 12, \"row\": 3, \"t\": 0.4, \"hands\": [{\"side\": \"right\", "
         "\"keypoints\": [" +
         points + "], \"valid\": {\"cam00\": [" + cam00 + "], \"cam01\": [" + cam01 +
         "]}}]}";
}

TEST(Hands3dJsonl, ReadsPointsMissingPointsAndValidity) {
  testing::TempDir dir;
  const auto path = dir.path() / "keypoints3d.jsonl";
  WriteHands3dJsonl(path, {Line(), Line()});
  const std::vector<Hands3dRow> rows = ReadHands3dJsonl(path);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].frame, 12);
  EXPECT_DOUBLE_EQ(rows[0].t, 0.4);
  ASSERT_EQ(rows[0].hands.size(), 1u);
  const Hand3dRecord& hand = rows[0].hands[0];
  EXPECT_EQ(hand.side, HandSide::kRight);
  EXPECT_FALSE(hand.points[3].has_value());
  ASSERT_TRUE(hand.points[7].has_value());
  EXPECT_NEAR(hand.points[7]->x(), 0.007, 1e-12);
  EXPECT_DOUBLE_EQ(hand.points[7]->z(), 0.5);
  EXPECT_DOUBLE_EQ(hand.reprojection_error_px[7], 1.5);
  EXPECT_EQ(hand.valid_views[7], 2);
  ASSERT_EQ(hand.valid.size(), 2u);
  EXPECT_EQ(
      std::count(hand.valid.at("cam00").begin(), hand.valid.at("cam00").end(), true), 20);
  EXPECT_TRUE(hand.valid.at("cam01")[0]);
  EXPECT_FALSE(hand.valid.at("cam01")[1]);
}

TEST(Hands3dJsonl, MalformedLineNamesFileLineAndKey) {
  testing::TempDir dir;
  const auto path = dir.path() / "keypoints3d.jsonl";
  std::string bad = Line();
  bad.replace(bad.find("\"right\""), 7, "\"middle\"");
  WriteHands3dJsonl(path, {Line(), bad});
  const std::string message = testing::ErrorMessage([&] { ReadHands3dJsonl(path); });
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find(":2"), std::string::npos) << message;
  EXPECT_NE(message.find("hands[0].side"), std::string::npos) << message;

  std::ofstream(path) << "{\"frame\": 1, \"hands\": [";
  EXPECT_NE(testing::ErrorMessage([&] { ReadHands3dJsonl(path); }).find(path.string()),
            std::string::npos);
  EXPECT_NE(testing::ErrorMessage([&] {
              ReadHands3dJsonl(dir.path() / "none.jsonl");
            }).find("none.jsonl"),
            std::string::npos);
}

}  // namespace
}  // namespace hoikit
