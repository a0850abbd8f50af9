// Objectron's SSD decoding against closed forms: the anchor grid, a box encoded by the
// inverse of the decoding, and per-class suppression.
#include "hoikit/detect/object_decode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace hoikit {
namespace {

TEST(OidV4Anchors, FollowTheMultipleGridLayout) {
  const std::vector<SsdAnchor> a = OidV4Anchors();
  ASSERT_EQ(a.size(), 1917u);  // 19²·3 + 10²·6 + 5²·6 + 3²·6 + 2²·6 + 1·6
  // Lowest layer, first cell: (0.1, 1), (0.2, 2), (0.2, 1/2).
  EXPECT_DOUBLE_EQ(a[0].x, 0.5 / 19);
  EXPECT_DOUBLE_EQ(a[0].width, 0.1);
  EXPECT_DOUBLE_EQ(a[1].width, 0.2 * std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(a[2].height, 0.2 * std::sqrt(2.0));
  // Second cell of the lowest layer moves right by one 19th.
  EXPECT_DOUBLE_EQ(a[3].x, 1.5 / 19);
  // Layer 1 (scale 0.35): its first anchor follows the 1083 of layer 0.
  EXPECT_DOUBLE_EQ(a[1083].width, 0.35);
  EXPECT_DOUBLE_EQ(a[1083].x, 0.05);
  // The very last anchor: 1x1 cell, interpolated scale sqrt(0.95 · 1).
  EXPECT_DOUBLE_EQ(a.back().x, 0.5);
  EXPECT_DOUBLE_EQ(a.back().width, std::sqrt(0.95));
}

TEST(DecodeObjectBoxes, InvertsTheBoxEncoding) {
  const std::vector<SsdAnchor> anchors = {{0.5, 0.5, 0.2, 0.4}, {0.2, 0.2, 0.1, 0.1}};
  // Box centre (0.53, 0.44), size (0.3, 0.2) relative to anchor 0.
  std::vector<float> enc = {static_cast<float>((0.44 - 0.5) / 0.4 * 10),
                            static_cast<float>((0.53 - 0.5) / 0.2 * 10),
                            static_cast<float>(std::log(0.2 / 0.4) * 5),
                            static_cast<float>(std::log(0.3 / 0.2) * 5),
                            0, 0, 0, 0};
  std::vector<float> logits(2 * 3, -10.0f);
  logits[0] = 9.0f;   // background, never reported
  logits[2] = 2.0f;   // anchor 0: class 2 at sigmoid(2) = 0.881
  logits[4] = -1.0f;  // anchor 1: class 1 at 0.269, below the threshold
  const auto boxes = DecodeObjectBoxes(enc.data(), logits.data(), anchors, 3, 0.5);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_EQ(boxes[0].class_id, 2);
  EXPECT_NEAR(boxes[0].score, 1.0 / (1.0 + std::exp(-2.0)), 1e-9);
  EXPECT_NEAR(boxes[0].center.x(), 0.53, 1e-6);
  EXPECT_NEAR(boxes[0].center.y(), 0.44, 1e-6);
  EXPECT_NEAR(boxes[0].size.x(), 0.3, 1e-6);
  EXPECT_NEAR(boxes[0].size.y(), 0.2, 1e-6);
}

ObjectBox Box(double x, double y, double s, int class_id, double score) {
  return {{x, y}, {s, s}, class_id, score};
}

TEST(SuppressObjectBoxes, KeepsTheBestOfEachOverlappingGroupPerClass) {
  const auto kept = SuppressObjectBoxes(
      {Box(0.5, 0.5, 0.2, 1, 0.7), Box(0.51, 0.5, 0.2, 1, 0.9),  // one object
       Box(0.5, 0.5, 0.2, 2, 0.6),                                // another class
       Box(0.9, 0.9, 0.1, 1, 0.8)},                               // far away
      0.4, 10);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_DOUBLE_EQ(kept[0].score, 0.9);
  EXPECT_DOUBLE_EQ(kept[1].score, 0.8);
  EXPECT_EQ(kept[2].class_id, 2);
  EXPECT_EQ(SuppressObjectBoxes({Box(0.5, 0.5, 0.2, 1, 0.7), Box(0.1, 0.1, 0.1, 1, 0.6)},
                                0.4, 1)
                .size(),
            1u);
}

TEST(ObjectBoxIou, IsTheAreaRatioOfIntersectionAndUnion) {
  // Two unit squares overlapping by half: 0.5 / 1.5.
  EXPECT_NEAR(ObjectBoxIou(Box(0, 0, 1, 1, 1), Box(0.5, 0, 1, 1, 1)), 1.0 / 3.0, 1e-12);
  EXPECT_EQ(ObjectBoxIou(Box(0, 0, 1, 1, 1), Box(5, 5, 1, 1, 1)), 0.0);
}

}  // namespace
}  // namespace hoikit
