#include "hoikit/metrics/hand_eval.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hoikit/core/error.h"
#include "hoikit/testing/random.h"

namespace hoikit {
namespace {

std::vector<HandFrame> RandomHands(std::mt19937& rng, int n, int vertices) {
  std::vector<HandFrame> frames(n);
  for (HandFrame& f : frames) {
    f.keypoints = testing::RandomPoints(rng, 21);
    f.vertices = testing::RandomPoints(rng, vertices);
  }
  return frames;
}

TEST(EvaluateHands, ShiftedPredictionHasKnownErrors) {
  std::mt19937 rng(3);
  const std::vector<HandFrame> gt = RandomHands(rng, 10, 50);
  std::vector<HandFrame> pred = gt;
  const Eigen::Vector3d shift(0.003, 0.004, 0.0);  // 5 mm
  for (HandFrame& f : pred) {
    f.keypoints.colwise() += shift;
    f.vertices.colwise() += shift;
  }
  const HandEvalSummary s = EvaluateHands(gt, pred);
  EXPECT_EQ(s.num_evaluated, 10);
  EXPECT_NEAR(s.keypoints.mean, 0.005, 1e-15);
  EXPECT_NEAR(s.keypoints_root_relative.mean, 0.0, 1e-15);
  EXPECT_LT(s.keypoints_pa.mean, 1e-7);
  EXPECT_LT(s.keypoints_scale_translation.mean, 1e-15);
  ASSERT_TRUE(s.vertices.has_value());
  EXPECT_NEAR(s.vertices->mean, 0.005, 1e-15);
  EXPECT_LT(s.vertices_pa->mean, 1e-7);
  EXPECT_EQ(s.fscore[0], 1.0);  // aligned: exact
  EXPECT_EQ(s.fscore[1], 1.0);
}

TEST(EvaluateHands, NanPredictionIsAFailureNotAveragedIn) {
  std::mt19937 rng(5);
  const std::vector<HandFrame> gt = RandomHands(rng, 4, 10);
  std::vector<HandFrame> pred = gt;
  for (HandFrame& f : pred) f.keypoints.colwise() += Eigen::Vector3d(0.01, 0, 0);
  pred[2].keypoints(1, 7) = std::nan("");
  const HandEvalSummary s = EvaluateHands(gt, pred);
  ASSERT_EQ(s.failed_frames, std::vector<int>{2});
  EXPECT_EQ(s.num_evaluated, 3);
  EXPECT_NEAR(s.keypoints.mean, 0.01, 1e-15);
}

TEST(EvaluateHands, RefusesMismatchedCountsNamingBoth) {
  std::mt19937 rng(6);
  const std::vector<HandFrame> gt = RandomHands(rng, 4, 10);
  const std::vector<HandFrame> three(gt.begin(), gt.begin() + 3);
  try {
    EvaluateHands(gt, three);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("3 frames"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("has 4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(EvaluateHands({}, {}), Error);
  std::vector<HandFrame> no_mesh = gt;
  for (HandFrame& f : no_mesh) f.vertices.resize(3, 0);
  EXPECT_THROW(EvaluateHands(gt, no_mesh), Error);
}

// A non-MANO mesh (other vertex count) is aligned with the keypoint transform, as
// FreiHAND does; MPVPE is then undefined.
TEST(EvaluateHands, OtherVertexCountUsesKeypointTransform) {
  std::mt19937 rng(8);
  const std::vector<HandFrame> gt = RandomHands(rng, 3, 40);
  std::vector<HandFrame> pred = RandomHands(rng, 3, 25);
  const HandEvalSummary s = EvaluateHands(gt, pred);
  EXPECT_FALSE(s.vertices_aligned_on_their_own);
  EXPECT_FALSE(s.vertices.has_value());
  EXPECT_EQ(s.fscore.size(), 2u);
}

TEST(EvaluateHands, AccelerationOnRootRelativeKeypoints) {
  std::mt19937 rng(9);
  const std::vector<HandFrame> gt = RandomHands(rng, 6, 0);
  std::vector<HandFrame> pred = gt;
  for (HandFrame& f : pred) f.keypoints.colwise() += Eigen::Vector3d(0.1, 0, 0);
  HandEvalOptions options;
  options.fps = 30.0;
  const HandEvalSummary s = EvaluateHands(gt, pred, options);
  ASSERT_TRUE(s.accel_per_frame2.has_value());
  EXPECT_LT(s.accel_per_frame2->mean, 1e-12);  // a constant offset has no acceleration
  EXPECT_EQ(s.accel_per_s2->count, 4);
}

}  // namespace
}  // namespace hoikit
