// The joint pose on degenerate views: two cameras at the same place (no baseline: the
// second adds no geometry), every marker collapsed to one pixel, and markers whose
// corners lie on one line. Each returns the right pose or a failure with its reason,
// and never a NaN in the pose or its covariance.
#include <gtest/gtest.h>

#include "hoikit/testing/marker_box.h"
#include "hoikit/testing/matchers.h"
#include "hoikit/tracking/body_pose.h"
#include "hoikit/tracking/body_views.h"

namespace hoikit {
namespace {

void ExpectNoNaN(const BodyPoseResult& r) {
  EXPECT_TRUE(r.ref_from_body.ToMatrix4().allFinite());
  EXPECT_TRUE(r.covariance.allFinite());
  EXPECT_TRUE(std::isfinite(r.rms_px));
  EXPECT_TRUE(std::isfinite(r.rot_sigma_deg()));
  if (!r.ok) {
    EXPECT_FALSE(r.failure.empty());
  }
}

TEST(BodyPoseDegenerate, TwoCamerasAtTheSamePlace) {
  const testing::TestSequence s = testing::MakeTestSequence(1, 0.2, 5, {0});
  std::vector<BodyView> views =
      MakeBodyViews(s.rig, s.steps[0], s.object_markers, Rigid3d());
  ASSERT_FALSE(views.empty());
  views.resize(1);
  views.push_back(views[0]);
  views[1].camera = views[0].camera + "_twin";
  const BodyPoseResult r = EstimateBodyPose(views, {}, BodyPoseOptions());
  ASSERT_TRUE(r.ok) << r.failure;
  ExpectNoNaN(r);
  EXPECT_THAT(r.ref_from_body,
              testing::IsNearRigid(s.box_from_object[0], testing::Degrees(2.0), 5e-3));
  // The twin repeats the same corners: at most it halves the variance.
  BodyPoseResult single = EstimateBodyPose({views[0]}, {}, BodyPoseOptions());
  ASSERT_TRUE(single.ok) << single.failure;
  EXPECT_GT(r.trans_sigma_mm(), 0.5 * single.trans_sigma_mm());
}

TEST(BodyPoseDegenerate, CollapsedOrCollinearMarkersFailWithAReason) {
  const testing::TestSequence s = testing::MakeTestSequence(1, 0.0, 6);
  std::vector<BodyView> views =
      MakeBodyViews(s.rig, s.steps[0], s.object_markers, Rigid3d());
  std::vector<BodyView> collapsed = views, collinear = views;
  for (BodyView& v : collapsed) {
    for (MarkerCorrespondence& m : v.markers) {
      for (auto& px : m.corners_px) px = m.corners_px[0];
    }
  }
  BodyPoseResult r = EstimateBodyPose(collapsed, {}, BodyPoseOptions());
  EXPECT_FALSE(r.ok);
  ExpectNoNaN(r);
  for (BodyView& v : collinear) {
    for (MarkerCorrespondence& m : v.markers) {
      for (int k = 0; k < 4; ++k) {
        m.corners_in_world[k] = Eigen::Vector3d(0.01 * k, 0.0, 0.0);
        m.corners_px[k] = v.intrinsics.ImgFromCam(
            v.cam_from_ref * (s.box_from_object[0] * m.corners_in_world[k]));
      }
    }
  }
  r = EstimateBodyPose(collinear, {}, BodyPoseOptions());
  EXPECT_FALSE(r.ok);
  ExpectNoNaN(r);
}

}  // namespace
}  // namespace hoikit
