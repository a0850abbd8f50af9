#include "hoikit/metrics/object_eval.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hoikit/core/error.h"
#include "hoikit/metrics/ycb_auc.h"
#include "hoikit/testing/random.h"

namespace hoikit {
namespace {

PoseRecord Record(int image, int object, double tx, double score = 1.0) {
  PoseRecord r;
  r.scene_id = 1;
  r.image_id = image;
  r.object_id = object;
  r.score = score;
  r.pose.translation = Eigen::Vector3d(tx, 0, 0.5);
  return r;
}

TEST(EvaluateObjects, ScoresMatchesMissesAndKeepsTheBestScore) {
  std::mt19937 rng(1);
  std::map<int, ObjectModel> models;
  models[5].points = testing::RandomPoints(rng, 200, 0.05);
  models[5].diameter = 0.1;
  const std::vector<PoseRecord> gt = {Record(0, 5, 0.0), Record(1, 5, 0.0),
                                      Record(2, 5, 0.0)};
  const std::vector<PoseRecord> est = {
      Record(0, 5, 0.005),        // 5 mm: correct at 0.1 D = 10 mm
      Record(1, 5, 0.05, 0.9),    // lower score: dropped
      Record(1, 5, 0.015, 0.95),  // 15 mm: wrong
      Record(7, 5, 0.0)};         // no ground truth: ignored
  const ObjectEvalSummary s = EvaluateObjects(gt, est, models);
  ASSERT_EQ(s.instances.size(), 3u);
  EXPECT_EQ(s.all.missing, 1);
  EXPECT_NEAR(s.instances[0].add, 0.005, 1e-15);
  EXPECT_NEAR(s.instances[1].add, 0.015, 1e-15);
  EXPECT_TRUE(std::isinf(s.instances[2].add));
  EXPECT_NEAR(s.all.add_or_adds_01d, 1.0 / 3, 1e-15);
  EXPECT_NEAR(s.all.add_below_2cm, 2.0 / 3, 1e-15);
  const std::vector<double> add = {0.005, 0.015, INFINITY};
  EXPECT_EQ(s.all.add_auc, YcbVideoAuc(add));
  EXPECT_NEAR(s.all.mean_translation_error, 0.01, 1e-15);
  ASSERT_EQ(s.failures.size(), 1u);
  EXPECT_NE(s.failures[0].find("image 2"), std::string::npos);
}

TEST(EvaluateObjects, NonFiniteEstimateIsAFailure) {
  std::mt19937 rng(2);
  std::map<int, ObjectModel> models;
  models[1].points = testing::RandomPoints(rng, 50, 0.05);
  std::vector<PoseRecord> est = {Record(0, 1, 0.0)};
  est[0].pose.rotation(0, 0) = std::nan("");
  const ObjectEvalSummary s = EvaluateObjects({Record(0, 1, 0.0)}, est, models);
  EXPECT_EQ(s.all.missing, 1);
  EXPECT_EQ(s.failures.size(), 1u);
}

TEST(EvaluateObjects, RefusesEmptyGroundTruthAndMissingModels) {
  EXPECT_THROW(EvaluateObjects({}, {}, {}), Error);
  EXPECT_THROW(EvaluateObjects({Record(0, 3, 0.0)}, {}, {}), Error);
}

}  // namespace
}  // namespace hoikit
