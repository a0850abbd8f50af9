#include "hoikit/metrics/mesh_inside.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "hoikit/testing/meshes.h"
#include "hoikit/testing/random.h"

namespace hoikit {
namespace {

TEST(IsClosed, BoxAndOctahedronAreClosedAnOpenBoxIsNot) {
  EXPECT_TRUE(IsClosed(testing::Box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones())));
  EXPECT_TRUE(IsClosed(testing::Octahedron(1.0)));
  TriangleMesh open = testing::Box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  open.faces.conservativeResize(3, 10);
  EXPECT_FALSE(IsClosed(open));
}

// Rays through the face diagonals of the box (x == y on the top and bottom faces)
// and through the octahedron's apexes and edges must count one crossing per sheet.
TEST(InsideTester, ExactOnSharedEdgesAndVertices) {
  const TriangleMesh box = testing::Box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  const InsideTester in_box(box);
  for (const double t : {0.1, 0.25, 0.5, 0.75, 0.9}) {
    EXPECT_EQ(in_box.WindingNumber(Eigen::Vector3d(t, t, 0.5)), 1) << t;
    EXPECT_EQ(in_box.WindingNumber(Eigen::Vector3d(t, t, -0.5)), 0) << t;
    EXPECT_EQ(in_box.WindingNumber(Eigen::Vector3d(t, t, 1.5)), 0) << t;
  }
  const TriangleMesh oct = testing::Octahedron(1.0);
  const InsideTester in_oct(oct);
  EXPECT_EQ(in_oct.WindingNumber(Eigen::Vector3d(0, 0, 0.5)), 1);  // below the apex
  EXPECT_EQ(in_oct.WindingNumber(Eigen::Vector3d(0, 0, 0)), 1);
  EXPECT_EQ(in_oct.WindingNumber(Eigen::Vector3d(0, 0, -2)), 0);  // through both apexes
  EXPECT_EQ(in_oct.WindingNumber(Eigen::Vector3d(0, 0.25, 0.1)), 1);  // under an edge
  EXPECT_EQ(in_oct.WindingNumber(Eigen::Vector3d(0.25, 0, -3)), 0);
}

TEST(InsideTester, MatchesAnalyticInsideAndWindingNumberOnRandomPoints) {
  std::mt19937 rng(3);
  const TriangleMesh oct = testing::Octahedron(0.1);
  const InsideTester in_oct(oct);
  const Eigen::Matrix3Xd q = testing::RandomPoints(rng, 5000, 0.12);
  for (int i = 0; i < q.cols(); ++i) {
    const double l1 = q.col(i).lpNorm<1>();
    if (std::abs(l1 - 0.1) < 1e-9) continue;
    const bool inside = l1 < 0.1;
    ASSERT_EQ(in_oct.Contains(q.col(i)), inside) << q.col(i).transpose();
    ASSERT_NEAR(GeneralizedWindingNumber(oct, q.col(i)), inside ? 1.0 : 0.0, 1e-9);
  }
}

// Query points on a lattice that hits mesh vertices and edges exactly in projection.
TEST(InsideTester, LatticeThroughVerticesMatchesAnalytic) {
  const TriangleMesh oct = testing::Octahedron(1.0);
  const InsideTester in_oct(oct);
  for (int i = -4; i <= 4; ++i) {
    for (int j = -4; j <= 4; ++j) {
      for (const double z : {-0.3, 0.05, 0.3}) {
        const Eigen::Vector3d p(i * 0.25, j * 0.25, z);
        const double l1 = p.lpNorm<1>();
        if (std::abs(l1 - 1.0) < 1e-12) continue;
        EXPECT_EQ(in_oct.Contains(p), l1 < 1.0) << p.transpose();
      }
    }
  }
}

}  // namespace
}  // namespace hoikit

namespace hoikit {
namespace {

// A box in general position (rotated, shifted) against the solid-angle winding number.
TEST(InsideTester, RotatedBoxMatchesGeneralizedWindingNumber) {
  std::mt19937 rng(11);
  TriangleMesh box = testing::Box(Eigen::Vector3d(-0.03, -0.02, -0.01),
                                  Eigen::Vector3d(0.03, 0.02, 0.01));
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  box.vertices = (r * box.vertices).colwise() + Eigen::Vector3d(0.01, 0.0, 0.02);
  const InsideTester inside(box);
  const Eigen::Matrix3Xd q = testing::RandomPoints(rng, 3000, 0.05);
  for (int i = 0; i < q.cols(); ++i) {
    const double w = GeneralizedWindingNumber(box, q.col(i));
    if (std::abs(w - 0.5) < 0.45) continue;  // on the surface, up to rounding
    ASSERT_EQ(inside.Contains(q.col(i)), w > 0.5) << q.col(i).transpose();
  }
}

}  // namespace
}  // namespace hoikit
