#include "hoikit/markers/marker_map.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

Marker MakeMarker(int id, std::string part = {}) {
  Marker m;
  m.id = id;
  m.part = std::move(part);
  m.corners_in_body = SquareMarkerCorners(0.04, Rigid3d());
  return m;
}

TEST(SquareMarkerCorners, FollowArucoOrderFacingTheMarker) {
  // Identity pose: the viewer looks down -z at the marker, x right, y up.
  const auto c = SquareMarkerCorners(0.1, Rigid3d());
  EXPECT_TRUE(c[0].isApprox(Eigen::Vector3d(-0.05, 0.05, 0)));   // top-left
  EXPECT_TRUE(c[1].isApprox(Eigen::Vector3d(0.05, 0.05, 0)));    // top-right
  EXPECT_TRUE(c[2].isApprox(Eigen::Vector3d(0.05, -0.05, 0)));   // bottom-right
  EXPECT_TRUE(c[3].isApprox(Eigen::Vector3d(-0.05, -0.05, 0)));  // bottom-left
  // The corners run clockwise as seen from +z: (c1-c0) x (c2-c1) points to -z.
  EXPECT_LT((c[1] - c[0]).cross(c[2] - c[1]).z(), 0.0);
}

TEST(SquareMarkerCorners, AppliesThePose) {
  const Rigid3d body_from_marker(
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized())),
      Eigen::Vector3d(0.1, -0.2, 0.3));
  const auto c = SquareMarkerCorners(0.05, body_from_marker);
  Marker m;
  m.corners_in_body = c;
  EXPECT_NEAR(m.Side(), 0.05, 1e-15);
  EXPECT_TRUE(m.Center().isApprox(body_from_marker.translation, 1e-14));
}

TEST(MarkerMap, FindsByIdAndKeepsOrder) {
  MarkerMap map;
  EXPECT_TRUE(map.Add(MakeMarker(7)));
  EXPECT_TRUE(map.Add(MakeMarker(3)));
  EXPECT_FALSE(map.Add(MakeMarker(7)));
  ASSERT_EQ(map.size(), 2u);
  EXPECT_EQ(map.Ids(), (std::vector<int>{7, 3}));
  ASSERT_NE(map.Find(3), nullptr);
  EXPECT_EQ(map.Find(3)->id, 3);
  EXPECT_EQ(map.Find(4), nullptr);
  EXPECT_TRUE(map.Contains(7));
  EXPECT_TRUE(map.Parts().empty());
}

TEST(MarkerMap, ConstructorRefusesDuplicateIds) {
  try {
    MarkerMap map(
        {MakeMarker(1), MakeMarker(2), MakeMarker(1), MakeMarker(2), MakeMarker(5)});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("duplicate marker ids: 1, 2"), std::string::npos)
        << e.what();
  }
}

TEST(MarkerMap, PartsInOrderOfFirstAppearance) {
  const MarkerMap map({MakeMarker(10, "thumb"), MakeMarker(11, "index"),
                       MakeMarker(12, "thumb"), MakeMarker(13, "pinky")});
  EXPECT_EQ(map.Parts(), (std::vector<std::string>{"thumb", "index", "pinky"}));
  const MarkerMap thumb = map.Part("thumb");
  EXPECT_EQ(thumb.Ids(), (std::vector<int>{10, 12}));
  ASSERT_NE(thumb.Find(12), nullptr);
  EXPECT_EQ(thumb.Find(11), nullptr);
}

TEST(MarkerMap, LookupStaysValidAfterManyAdds) {
  MarkerMap map;
  for (int id = 0; id < 1000; ++id) ASSERT_TRUE(map.Add(MakeMarker(999 - id)));
  for (int id = 0; id < 1000; ++id) {
    ASSERT_NE(map.Find(id), nullptr);
    EXPECT_EQ(map.Find(id)->id, id);
  }
  EXPECT_EQ(DuplicateMarkerIds(map.markers()), std::vector<int>{});
}

}  // namespace
}  // namespace hoikit
