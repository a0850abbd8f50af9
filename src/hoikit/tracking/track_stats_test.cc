#include "hoikit/tracking/track_stats.h"

#include <gtest/gtest.h>

#include <numbers>

#include "hoikit/testing/marker_box.h"
#include "hoikit/tracking/contacts.h"

namespace hoikit {
namespace {

TEST(ErrorDirection, RecoversBiasCovarianceAndEllipse) {
  // Points on an ellipse of semi-axes 2 and 1 rotated by 30 degrees, shifted by bias.
  const double angle = std::numbers::pi / 6;
  const Eigen::Rotation2Dd rot(angle);
  const Eigen::Vector2d bias(0.5, -0.25);
  std::vector<Eigen::Vector2d> e;
  const int n = 3600;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    e.push_back(bias + rot * Eigen::Vector2d(2 * std::sqrt(2.0) * std::cos(t),
                                             std::sqrt(2.0) * std::sin(t)));
  }
  const ErrorDirection d = ComputeErrorDirection(e);
  EXPECT_EQ(d.count, n);
  EXPECT_NEAR(d.mean_px.x(), 0.5, 1e-9);
  EXPECT_NEAR(d.mean_px.y(), -0.25, 1e-9);
  // Variance of sqrt(2) a cos(t) over a full period is a^2 (n/(n-1) aside).
  EXPECT_NEAR(d.sigma_major_px, 2.0, 1e-3);
  EXPECT_NEAR(d.sigma_minor_px, 1.0, 1e-3);
  EXPECT_NEAR(d.major_angle_rad, angle, 1e-6);
  EXPECT_NEAR(d.covariance_px2(0, 1), d.covariance_px2(1, 0), 1e-12);
}

TEST(ErrorDirection, FewSamplesAreZeroNotNaN) {
  EXPECT_EQ(ComputeErrorDirection({}).count, 0);
  const ErrorDirection one = ComputeErrorDirection({Eigen::Vector2d(1, 2)});
  EXPECT_EQ(one.mean_px, Eigen::Vector2d(1, 2));
  EXPECT_EQ(one.sigma_major_px, 0.0);
}

TEST(TrackTables, RowsPerCameraAddUpToTheOverallRow) {
  const testing::TestSequence s = testing::MakeTestSequence(6, 0.2, 21);
  TrackInput input;
  input.rig = s.rig;
  input.object_markers = s.object_markers;
  input.fingertip_markers = s.fingertip_markers;
  input.fingers = {"thumb", "index", "middle", "pinky"};
  input.steps = s.steps;
  input.step_rotation_rad = 2 * std::numbers::pi / 6;
  const TrackResult r = TrackSequence(input, TrackOptions());
  const std::vector<BodyErrorTable> tables =
      MakeTrackTables(r, s.rig.Names(), input.fingers);
  ASSERT_EQ(tables.size(), 5u);
  EXPECT_EQ(tables[0].body, "object");
  for (const BodyErrorTable& t : tables) {
    ASSERT_EQ(t.rows.size(), 5u);
    int markers = 0, corners = 0;
    for (int i = 0; i < 4; ++i) {
      markers += t.rows[i].num_markers;
      corners += t.rows[i].stats.count;
    }
    EXPECT_EQ(t.overall().camera, "overall");
    EXPECT_EQ(markers, t.overall().num_markers);
    EXPECT_EQ(corners, t.overall().stats.count);
    EXPECT_EQ(corners, 4 * markers);
    EXPECT_EQ(t.direction.count, corners);
    EXPECT_LT(t.overall().stats.mean_px, 0.5) << t.body;
    EXPECT_LT(t.direction.mean_px.norm(), 0.1) << t.body;
  }
}

TEST(Contacts, ContactPointSitsOnThePadOfTheSensorFace) {
  const MarkerMap fingertips = testing::MakeFingertipMarkers();
  const MarkerMap index = fingertips.Part("index");
  EXPECT_NEAR(FingertipHalfSide(index), 0.01, 1e-12);
  const Eigen::Vector3d c = ContactInFinger(index, ContactOptions());
  EXPECT_TRUE(c.isApprox(Eigen::Vector3d(0, 0, 0.012), 1e-12));
  const auto poses = testing::MakeObjectFromFinger();
  const ContactPoint p = MakeContact(3, "index", poses[1], c, ContactOptions());
  // The test fingertips touch the object's +z face (z = 0.025).
  EXPECT_NEAR(p.point_in_object.z(), 0.025, 1e-12);
  EXPECT_TRUE(p.normal_in_object.isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
  EXPECT_EQ(p.step, 3);
}

}  // namespace
}  // namespace hoikit
