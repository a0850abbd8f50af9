// Robust multi-view triangulation on degenerate rigs: every camera at the same place
// (coincident centres, no baseline) and parallel rays (a point at infinity). Neither
// fixes a depth: the result must be a failure status with a zero point, never a NaN
// and never an ok point.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hoikit/multiview/robust_point.h"
#include "hoikit/testing/ring_rig.h"

namespace hoikit {
namespace {

void ExpectFailed(const RobustPoint& p) {
  EXPECT_FALSE(p.ok()) << ToString(p.status);
  EXPECT_TRUE(p.point_in_rig.allFinite());
  EXPECT_EQ(p.point_in_rig, Eigen::Vector3d::Zero());
  EXPECT_TRUE(std::isfinite(p.reprojection_error_px));
}

TEST(RobustPointDegenerate, CamerasAtTheSamePlace) {
  const ViewSet ring = ViewSet::FromRig(testing::RingRig(4));
  ViewSet same;
  for (int v = 0; v < 4; ++v) {
    same.views.push_back(ring.views[0]);
    same.views.back().name = "twin" + std::to_string(v);
  }
  const Eigen::Vector3d truth(0.05, -0.08, 0.12);
  Eigen::Vector2d pixel;
  ASSERT_TRUE(ProjectToView(same.views[0], truth, &pixel));
  std::vector<ViewObservation> observations(4);
  for (int v = 0; v < 4; ++v) {
    ASSERT_TRUE(MakeObservation(same, v, pixel + Eigen::Vector2d(0.3 * v, -0.2 * v), 1.0,
                                &observations[v]));
  }
  for (const RobustMethod method : {RobustMethod::kRansac, RobustMethod::kBestSubset}) {
    RobustTriangulationOptions options;
    options.method = method;
    ExpectFailed(TriangulateRobust(same, observations, options));
  }
}

TEST(RobustPointDegenerate, ParallelRays) {
  const ViewSet ring = ViewSet::FromRig(testing::RingRig(4));
  ViewSet shifted;
  for (int v = 0; v < 3; ++v) {  // the same camera moved sideways: parallel axes
    View view = ring.views[0];
    view.name = "shifted" + std::to_string(v);
    view.translation += Eigen::Vector3d(0.1 * v, 0.0, 0.0);
    view.cam_from_rig.col(3) = view.translation;
    view.center_in_rig = -view.rotation.transpose() * view.translation;
    shifted.views.push_back(view);
  }
  std::vector<ViewObservation> observations(3);
  for (int v = 0; v < 3; ++v) {  // the same pixel in each: rays meet at infinity
    ASSERT_TRUE(MakeObservation(shifted, v, Eigen::Vector2d(700, 400), 1.0,
                                &observations[v]));
  }
  for (const RobustMethod method : {RobustMethod::kRansac, RobustMethod::kBestSubset}) {
    RobustTriangulationOptions options;
    options.method = method;
    ExpectFailed(TriangulateRobust(shifted, observations, options));
  }
}

}  // namespace
}  // namespace hoikit
