#include "hoikit/object_pose/box_keypoints.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hoikit {
namespace {

TEST(BoxKeypoints, ObjectronOrder) {
  const Eigen::Vector3d size(0.2, 0.4, 0.6);
  const std::vector<Eigen::Vector3d> k = BoxKeypointsInObject(size);
  ASSERT_EQ(k.size(), 9u);
  EXPECT_EQ(k[0], Eigen::Vector3d::Zero());
  // objectron/dataset/box.py: [-w,-h,-d], [-w,-h,+d], [-w,+h,-d], [-w,+h,+d],
  // [+w,-h,-d], [+w,-h,+d], [+w,+h,-d], [+w,+h,+d] with w, h, d the half extents.
  const double expected[8][3] = {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, -1}, {-1, 1, 1},
                                 {1, -1, -1},  {1, -1, 1},  {1, 1, -1},  {1, 1, 1}};
  for (int i = 0; i < 8; ++i) {
    for (int a = 0; a < 3; ++a) EXPECT_EQ(k[i + 1][a], expected[i][a] * 0.5 * size[a]);
  }
}

TEST(BoxKeypoints, EdgesRunAlongTheirAxis) {
  const Eigen::Vector3d size(0.2, 0.4, 0.6);
  const std::vector<Eigen::Vector3d> k = BoxKeypointsInObject(size);
  for (int e = 0; e < 12; ++e) {
    const int axis = e / 4;
    const Eigen::Vector3d d = k[kBoxEdges[e].second] - k[kBoxEdges[e].first];
    EXPECT_NEAR(d.norm(), size[axis], 1e-15) << "edge " << e;
    EXPECT_NEAR(std::abs(d[axis]), size[axis], 1e-15) << "edge " << e;
  }
}

TEST(BoxKeypoints, SurfacePointsLieOnTheFaces) {
  const Eigen::Vector3d size(0.1, 0.2, 0.3);
  const Eigen::Matrix3Xd p = BoxSurfacePoints(size, 4);
  ASSERT_EQ(p.cols(), 6 * 16);
  for (int i = 0; i < p.cols(); ++i) {
    int on_face = 0;
    for (int a = 0; a < 3; ++a) {
      EXPECT_LE(std::abs(p(a, i)), 0.5 * size[a] + 1e-15);
      if (std::abs(std::abs(p(a, i)) - 0.5 * size[a]) < 1e-15) ++on_face;
    }
    EXPECT_EQ(on_face, 1) << "point " << i;
  }
  EXPECT_NEAR(p.rowwise().mean().norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace hoikit
