#include "hoikit/detect/keypoints_json.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace hoikit::detect {
namespace {

TEST(KeypointFrameToJsonLine, FollowsTheDesignFormat) {
  KeypointFrame frame;
  frame.frame = 12;
  frame.camera = "left";
  frame.t = 0.4;
  HandDetection hand;
  hand.side = HandSide::kRight;
  hand.score = 0.98123;
  std::array<Eigen::Vector3d, kNumHandKeypoints> world;
  for (int i = 0; i < kNumHandKeypoints; ++i) {
    hand.keypoints[i].pixel = {100.0 + i + 0.12345, 50.0 - i};
    hand.keypoints[i].score = 0.5;
    world[i] = {0.01 * i, -0.002, 0.0301234};
  }
  hand.world = world;
  frame.hands.push_back(hand);

  const std::string line = KeypointFrameToJsonLine(frame);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_EQ(
      line.rfind(R"({"frame":12,"camera":"left","t":0.4,"hands":[{"side":"right",)", 0),
      0u)
      << line;
  const auto j = nlohmann::json::parse(line);
  ASSERT_EQ(j["hands"].size(), 1u);
  const auto& h = j["hands"][0];
  EXPECT_DOUBLE_EQ(h["score"].get<double>(), 0.9812);
  ASSERT_EQ(h["keypoints"].size(), 21u);
  EXPECT_DOUBLE_EQ(h["keypoints"][3][0].get<double>(), 103.123);
  EXPECT_DOUBLE_EQ(h["keypoints"][3][1].get<double>(), 47.0);
  EXPECT_DOUBLE_EQ(h["keypoints"][3][2].get<double>(), 0.5);
  ASSERT_EQ(h["world"].size(), 21u);
  EXPECT_DOUBLE_EQ(h["world"][20][0].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(h["world"][20][2].get<double>(), 0.03012);
}

TEST(KeypointFrameToJsonLine, NoHandsAndNoWorld) {
  KeypointFrame frame;
  frame.camera = "cam0";
  EXPECT_EQ(KeypointFrameToJsonLine(frame),
            R"({"frame":0,"camera":"cam0","t":0.0,"hands":[]})");
  HandDetection hand;
  hand.side = HandSide::kLeft;
  frame.hands.push_back(hand);
  const auto j = nlohmann::json::parse(KeypointFrameToJsonLine(frame));
  EXPECT_EQ(j["hands"][0]["side"], "left");
  EXPECT_FALSE(j["hands"][0].contains("world"));
}

}  // namespace
}  // namespace hoikit::detect
