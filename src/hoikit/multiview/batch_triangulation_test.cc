#include "hoikit/multiview/batch_triangulation.h"

#include <gtest/gtest.h>

#include "hoikit/multiview/evaluation.h"
#include "hoikit/testing/point_batch.h"
#include "hoikit/testing/ring_rig.h"

namespace hoikit {
namespace {

TEST(BatchTriangulationTest, MeetsTheIssueTargetsOnTwelveViews) {
  const ViewSet views = ViewSet::FromRig(testing::RingRig(12));
  const testing::SyntheticBatch data = testing::MakeBatch(views, 2000, 2.0, 0.2, 7);
  BatchTriangulationOptions options;
  const BatchTriangulation result = TriangulateBatch(views, data.batch, options);
  EXPECT_EQ(result.summary.num_points, 2000);
  EXPECT_EQ(result.summary.num_ok, 2000);
  // Pass 1 points are still pulled by gross errors inside 30 px, which inflates the
  // noise estimate a little (about 15 %); the radius only needs it roughly.
  for (const double sigma : result.summary.noise_sigma_px) {
    EXPECT_NEAR(sigma, 2.0, 0.4);
  }
  const TriangulationEvaluation e = EvaluateTriangulation(
      views, data.batch, result, data.truth, options.point.refinement);
  EXPECT_EQ(e.num_points, 2000);
  EXPECT_LE(e.mpjpe_mm, 1.1 * e.oracle_mpjpe_mm);
  EXPECT_GE(e.outlier_rejection, 0.95);
  EXPECT_LE(e.false_rejection, 0.02);
  EXPECT_GT(e.oracle_mpjpe_mm, 0.0);
}

TEST(BatchTriangulationTest, FixedRadiusAloneMissesSmallGrossErrors) {
  // Pass 1 alone (seed 003's 30 px) keeps displacements of 12-30 px: rejection is
  // worse than with the adaptive pass, which is why the pass exists.
  const ViewSet views = ViewSet::FromRig(testing::RingRig(12));
  const testing::SyntheticBatch data = testing::MakeBatch(views, 1000, 2.0, 0.2, 8);
  BatchTriangulationOptions fixed;
  fixed.adaptive.enabled = false;
  const TriangulationEvaluation e =
      EvaluateTriangulation(views, data.batch, TriangulateBatch(views, data.batch, fixed),
                            data.truth, fixed.point.refinement);
  EXPECT_LT(e.outlier_rejection, 0.95);
  EXPECT_GT(e.mpjpe_mm, 1.1 * e.oracle_mpjpe_mm);
}

TEST(BatchTriangulationTest, CountsMissingPoints) {
  const ViewSet views = ViewSet::FromRig(testing::RingRig(4));
  PointBatch batch;
  ViewObservation o;
  ASSERT_TRUE(MakeObservation(views, 0, {900, 600}, 1.0, &o));
  batch.observations.push_back(o);
  batch.EndPoint();  // one view only
  batch.EndPoint();  // no views
  const BatchTriangulation result = TriangulateBatch(views, batch, {});
  EXPECT_EQ(result.summary.num_too_few_views, 2);
  EXPECT_EQ(result.summary.num_ok, 0);
  EXPECT_FALSE(result.points[0].ok());
}

}  // namespace
}  // namespace hoikit
