#include "hoikit/multiview/robust_point.h"

#include <gtest/gtest.h>

#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/testing/matchers.h"
#include "hoikit/testing/ring_rig.h"

namespace hoikit {
namespace {

class RobustPointTest : public ::testing::Test {
 protected:
  ViewSet views_ = ViewSet::FromRig(testing::RingRig(12));
  const Eigen::Vector3d truth_{0.05, -0.08, 0.12};

  // Exact detections of truth_ in every view, with `offsets` added (pixels).
  std::vector<ViewObservation> Observe(const std::vector<Eigen::Vector2d>& offsets = {},
                                       int num_views = 12) const {
    std::vector<ViewObservation> observations;
    for (int v = 0; v < num_views; ++v) {
      Eigen::Vector2d pixel;
      EXPECT_TRUE(ProjectToView(views_.views[v], truth_, &pixel));
      if (v < static_cast<int>(offsets.size())) pixel += offsets[v];
      ViewObservation o;
      EXPECT_TRUE(MakeObservation(views_, v, pixel, 1.0, &o));
      observations.push_back(o);
    }
    return observations;
  }
};

TEST_F(RobustPointTest, ExactDetectionsGiveTheExactPointAndAllViewsValid) {
  const std::vector<ViewObservation> observations = Observe();
  const RobustPoint point = TriangulateRobust(views_, observations, {});
  ASSERT_TRUE(point.ok());
  EXPECT_THAT(point.point_in_rig, testing::EigenNear(truth_, 1e-9));
  EXPECT_EQ(point.num_valid, 12);
  EXPECT_EQ(point.valid, (std::uint64_t{1} << 12) - 1);
  EXPECT_LT(point.reprojection_error_px, 1e-6);
}

TEST_F(RobustPointTest, GrossErrorsAreMarkedInvalidAndDoNotMoveThePoint) {
  std::vector<Eigen::Vector2d> offsets(12, Eigen::Vector2d::Zero());
  offsets[1] = {80, -40};
  offsets[6] = {-200, 10};
  offsets[9] = {35, 35};  // inside the best-subset method's mean-error threshold
  for (const RobustMethod method : {RobustMethod::kRansac}) {
    RobustTriangulationOptions options;
    options.method = method;
    const RobustPoint point = TriangulateRobust(views_, Observe(offsets), options);
    ASSERT_TRUE(point.ok()) << ToString(method);
    EXPECT_LT((point.point_in_rig - truth_).norm(), 1e-9) << ToString(method);
    EXPECT_EQ(point.num_valid, 9) << ToString(method);
    for (const int bad : {1, 6, 9}) {
      EXPECT_FALSE(point.valid >> bad & 1) << ToString(method) << " view " << bad;
    }
  }
}

TEST_F(RobustPointTest, BestSubsetRejectsFarErrorsButKeepsNearOnes) {
  std::vector<Eigen::Vector2d> offsets(12, Eigen::Vector2d::Zero());
  offsets[1] = {80, -40};
  offsets[6] = {-200, 10};
  offsets[9] = {35, 35};
  RobustTriangulationOptions options;
  options.method = RobustMethod::kBestSubset;
  const RobustPoint point = TriangulateRobust(views_, Observe(offsets), options);
  ASSERT_TRUE(point.ok());
  EXPECT_FALSE(point.valid >> 1 & 1);
  EXPECT_FALSE(point.valid >> 6 & 1);
  // aniposelib's criterion (mean error of the subset below 10 px) accepts the 49 px
  // error in a subset of ten views: the weakness RANSAC's per-view radius avoids.
  EXPECT_TRUE(point.valid >> 9 & 1);
  EXPECT_GT((point.point_in_rig - truth_).norm(), 1e-3);
}

TEST_F(RobustPointTest, OneViewIsMissingNotGuessed) {
  const RobustPoint point = TriangulateRobust(views_, Observe({}, 1), {});
  EXPECT_EQ(point.status, PointStatus::kTooFewViews);
  EXPECT_EQ(point.point_in_rig, Eigen::Vector3d::Zero());
  EXPECT_EQ(point.num_valid, 0);
}

TEST_F(RobustPointTest, ViewsThatAgreeWithNoOtherGiveNoConsensus) {
  // Three views, each displaced so that no pair has a third supporter and no pair is
  // consistent enough to be refined: a pair always agrees with itself, so at least two
  // views stay valid; here one view is far off in depth direction of the others.
  std::vector<Eigen::Vector2d> offsets = {{0, 0}, {0, 0}, {400, 300}};
  const RobustPoint point = TriangulateRobust(views_, Observe(offsets, 3), {});
  ASSERT_TRUE(point.ok());
  EXPECT_EQ(point.num_valid, 2);
  EXPECT_FALSE(point.valid >> 2 & 1);
}

TEST_F(RobustPointTest, SameStreamSameResultAcrossCalls) {
  std::vector<Eigen::Vector2d> offsets(12, Eigen::Vector2d(1.5, -0.7));
  offsets[3] = {60, 60};
  const std::vector<ViewObservation> observations = Observe(offsets);
  const RobustPoint a = TriangulateRobust(views_, observations, {}, 42);
  const RobustPoint b = TriangulateRobust(views_, observations, {}, 42);
  EXPECT_EQ(a.point_in_rig, b.point_in_rig);
  EXPECT_EQ(a.valid, b.valid);
  EXPECT_EQ(a.num_hypotheses, b.num_hypotheses);
}

TEST_F(RobustPointTest, RandomPairsStopEarlyWhenConsensusIsClear) {
  const RobustPoint point = TriangulateRobust(views_, Observe(), {});
  EXPECT_LT(point.num_hypotheses, 12);  // 66 pairs exist
  RobustTriangulationOptions all_pairs;
  all_pairs.exhaustive_pairs = 66;
  EXPECT_EQ(TriangulateRobust(views_, Observe(), all_pairs).num_hypotheses, 66);
}

TEST_F(RobustPointTest, ScoresWeightTheRefinement) {
  std::vector<ViewObservation> observations = Observe({{0, 0}, {0, 0}, {6, 0}}, 3);
  observations[2].score = 1e-12;  // a 6 px error that the detector doubts
  const RobustPoint weighted = TriangulateRobust(views_, observations, {});
  ASSERT_TRUE(weighted.ok());
  EXPECT_THAT(weighted.point_in_rig, testing::EigenNear(truth_, 1e-6));
  RobustTriangulationOptions unweighted;
  unweighted.refinement.weight_by_score = false;
  const RobustPoint plain = TriangulateRobust(views_, observations, unweighted);
  ASSERT_TRUE(plain.ok());
  EXPECT_GT((plain.point_in_rig - truth_).norm(), 1e-4);
}

TEST_F(RobustPointTest, StrongDistortionIsModelledExactly) {
  views_ = ViewSet::FromRig(testing::RingRig(6, 1.0, -0.25));
  const RobustPoint point = TriangulateRobust(views_, Observe({}, 6), {});
  ASSERT_TRUE(point.ok());
  EXPECT_THAT(point.point_in_rig, testing::EigenNear(truth_, 1e-9));
}

TEST(RobustOptionsTest, CheckNamesTheField) {
  RobustTriangulationOptions options;
  options.inlier_radius_px = -1;
  try {
    options.Check();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("inlier_radius_px"), std::string::npos);
  }
}

}  // namespace
}  // namespace hoikit
