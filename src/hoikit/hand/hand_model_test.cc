#include "hoikit/hand/hand_model.h"

#include <gtest/gtest.h>

#include <random>

namespace hoikit {
namespace {

double Dist(const std::array<Eigen::Vector3d, kNumHandKeypoints>& p, int a, int b) {
  return (p[a] - p[b]).norm();
}

TEST(HandModel, BoneLengthsArePlausibleAndScaleWithSize) {
  std::mt19937_64 engine(1);
  std::normal_distribution<double> dist;
  const std::function<double()> rng = [&] { return dist(engine); };
  const HandShape avg = AverageHandShape();
  const auto p = HandKeypointsInHand(avg, HandArticulation{}, HandSide::kRight);
  // Wrist to middle MCP 8-10 cm, palm breadth at the MCPs 5-7 cm, middle finger 8-11 cm.
  EXPECT_GT(Dist(p, kWrist, kMiddleMcp), 0.080);
  EXPECT_LT(Dist(p, kWrist, kMiddleMcp), 0.100);
  EXPECT_GT(Dist(p, kIndexMcp, kPinkyMcp), 0.050);
  EXPECT_LT(Dist(p, kIndexMcp, kPinkyMcp), 0.070);
  EXPECT_NEAR(Dist(p, kMiddleMcp, kMiddleTip), 0.095, 0.01);  // straight finger
  const HandShape big = SubjectHandShape(1.15, 0.0, rng);
  const auto q = HandKeypointsInHand(big, HandArticulation{}, HandSide::kRight);
  for (int i = 1; i < kNumHandKeypoints; ++i) {
    EXPECT_NEAR(Dist(q, i, kHandParent[i]), 1.15 * Dist(p, i, kHandParent[i]), 1e-12);
  }
}

TEST(HandModel, PalmCentreIsOriginAndThumbOnPositiveX) {
  const auto p =
      HandKeypointsInHand(AverageHandShape(), HandArticulation{}, HandSide::kRight);
  EXPECT_LT(PalmCentre(p).norm(), 1e-12);
  EXPECT_GT(p[kThumbTip].x(), p[kPinkyMcp].x());
  EXPECT_GT(p[kMiddleTip].y(), p[kWrist].y());
  const auto l =
      HandKeypointsInHand(AverageHandShape(), HandArticulation{}, HandSide::kLeft);
  for (int i = 0; i < kNumHandKeypoints; ++i) {
    EXPECT_NEAR(l[i].x(), -p[i].x(), 1e-12);
    EXPECT_NEAR(l[i].y(), p[i].y(), 1e-12);
  }
}

TEST(HandModel, FlexionBendsTowardsThePalmAndKeepsLengths) {
  std::mt19937_64 engine(2);
  std::normal_distribution<double> dist;
  const std::function<double()> rng = [&] { return dist(engine); };
  const HandShape shape = AverageHandShape();
  const auto open = HandKeypointsInHand(shape, HandArticulation{}, HandSide::kRight);
  const auto fist = HandKeypointsInHand(
      shape, PresetArticulation(HandPosePreset::kFist, 0.0, rng), HandSide::kRight);
  EXPECT_GT(fist[kMiddleTip].z(), open[kMiddleTip].z() + 0.02);  // palmar
  EXPECT_LT(Dist(fist, kMiddleTip, kWrist), Dist(open, kMiddleTip, kWrist) - 0.05);
  for (int i = 1; i < kNumHandKeypoints; ++i) {
    EXPECT_NEAR(Dist(fist, i, kHandParent[i]), Dist(open, i, kHandParent[i]), 1e-12);
  }
  // The palm does not change with the articulation.
  for (int i : kPalmKeypoints) {
    EXPECT_NEAR((fist[i] - PalmCentre(fist)).norm(), (open[i] - PalmCentre(open)).norm(),
                1e-12);
  }
  const auto point = HandKeypointsInHand(
      shape, PresetArticulation(HandPosePreset::kPointing, 0.0, rng), HandSide::kRight);
  EXPECT_GT(Dist(point, kIndexTip, kWrist), Dist(point, kMiddleTip, kWrist) + 0.05);
}

TEST(Skeleton, NamesAndSides) {
  EXPECT_EQ(HandKeypointName(kIndexPip), "index_pip");
  EXPECT_EQ(ParseHandSide("left"), HandSide::kLeft);
  EXPECT_FALSE(ParseHandSide("Left").has_value());
}

}  // namespace
}  // namespace hoikit
