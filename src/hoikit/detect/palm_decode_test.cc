#include "hoikit/detect/palm_decode.h"

#include <gtest/gtest.h>

#include <vector>

namespace hoikit {
namespace {

TEST(PalmAnchors, MediaPipeLayout) {
  const std::vector<Anchor> anchors = PalmAnchors();
  ASSERT_EQ(anchors.size(), 2016u);  // 24*24*2 + 12*12*6
  EXPECT_DOUBLE_EQ(anchors[0].x, 0.5 / 24);
  EXPECT_DOUBLE_EQ(anchors[1].x, 0.5 / 24);  // two anchors per 8-pixel cell
  EXPECT_DOUBLE_EQ(anchors[2].x, 1.5 / 24);
  EXPECT_DOUBLE_EQ(anchors[48].y, 1.5 / 24);  // second row
  EXPECT_DOUBLE_EQ(anchors[1152].x, 0.5 / 12);
  EXPECT_DOUBLE_EQ(anchors[1157].x, 0.5 / 12);  // six per 16-pixel cell
  EXPECT_DOUBLE_EQ(anchors[1158].x, 1.5 / 12);
  EXPECT_DOUBLE_EQ(anchors.back().x, 11.5 / 12);
  EXPECT_DOUBLE_EQ(anchors.back().y, 11.5 / 12);
}

TEST(DecodePalms, RegressionRelativeToAnchorInInputPixels) {
  std::vector<Anchor> anchors = {{0.25, 0.5}, {0.75, 0.75}};
  std::vector<float> reg(2 * 18, 0.0f);
  std::vector<float> scores = {2.0f, -3.0f};  // sigmoid 0.88, 0.047
  reg[0] = 19.2f;                             // +0.1 in x
  reg[1] = -9.6f;                             // -0.05 in y
  reg[2] = 38.4f;                             // width 0.2
  reg[3] = 57.6f;                             // height 0.3
  reg[4 + 2 * 2] = 96.0f;                     // middle MCP +0.5 in x
  const auto palms = DecodePalms(reg.data(), scores.data(), anchors, 192, 0.5);
  ASSERT_EQ(palms.size(), 1u);
  EXPECT_NEAR(palms[0].score, 1.0 / (1.0 + std::exp(-2.0)), 1e-12);
  EXPECT_TRUE(palms[0].center.isApprox(Eigen::Vector2d(0.35, 0.45), 1e-6));
  EXPECT_TRUE(palms[0].size.isApprox(Eigen::Vector2d(0.2, 0.3), 1e-6));
  EXPECT_TRUE(
      palms[0].keypoints[kPalmMiddleMcp].isApprox(Eigen::Vector2d(0.75, 0.5), 1e-6));
  EXPECT_TRUE(palms[0].keypoints[kPalmWrist].isApprox(Eigen::Vector2d(0.25, 0.5), 1e-6));
}

PalmDetection Box(double x, double y, double side, double score) {
  PalmDetection d;
  d.center = {x, y};
  d.size = {side, side};
  d.score = score;
  for (auto& k : d.keypoints) k = d.center;
  return d;
}

TEST(WeightedNms, MergesOverlapsByScoreWeightAndKeepsSeparatePalms) {
  const auto out = WeightedNms({Box(0.1, 0.1, 0.1, 0.6), Box(0.5, 0.5, 0.1, 0.7),
                                Box(0.12, 0.1, 0.1, 0.9), Box(0.52, 0.5, 0.1, 0.7)},
                               0.3);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_DOUBLE_EQ(out[0].score, 0.9);  // best first, best score of its group
  EXPECT_NEAR(out[0].center.x(), (0.12 * 0.9 + 0.1 * 0.6) / 1.5, 1e-12);
  EXPECT_NEAR(out[0].keypoints[3].x(), out[0].center.x(), 1e-12);
  EXPECT_NEAR(out[1].center.x(), 0.51, 1e-12);
  EXPECT_DOUBLE_EQ(out[1].score, 0.7);
}

TEST(WeightedNms, BelowThresholdStaysApart) {
  // IoU of two unit boxes offset by 0.6 of a side: 0.4 / 1.6 = 0.25 < 0.3.
  const auto out = WeightedNms({Box(0.0, 0.0, 1.0, 0.9), Box(0.6, 0.0, 1.0, 0.8)}, 0.3);
  EXPECT_EQ(out.size(), 2u);
}

TEST(PalmToImage, ThroughTheLetterbox) {
  const CropRegion letterbox = LetterboxRegion(cv::Size(640, 480));
  PalmDetection p = Box(0.5, 0.5, 0.25, 0.9);
  p.keypoints[0] = {0.0, 0.0};
  const PalmDetection q = PalmToImage(p, letterbox);
  EXPECT_TRUE(q.center.isApprox(Eigen::Vector2d(319.5, 239.5)));
  EXPECT_TRUE(q.size.isApprox(Eigen::Vector2d(160, 160)));
  EXPECT_TRUE(q.keypoints[0].isApprox(Eigen::Vector2d(-0.5, -80.5)));
}

}  // namespace
}  // namespace hoikit
