#include "hoikit/geometry/mesh_surface.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "hoikit/core/error.h"
#include "hoikit/testing/meshes.h"
#include "hoikit/testing/random.h"

namespace hoikit {
namespace {

using testing::Blob;
using testing::Box;
using testing::Uniform;

TEST(MeshSurfaceTest, BoxDistancesAndSignsAreTheClosedForm) {
  // Box [0, 2] x [0, 1] x [0, 1]: outside points' distance to the box, inside points'
  // distance to the nearest face, including points nearest to edges and corners.
  const MeshSurface surface(Box({0, 0, 0}, {2, 1, 1}));
  ASSERT_TRUE(surface.closed());
  const SurfacePoint corner = surface.Closest({3, 2, 2});
  EXPECT_NEAR(corner.signed_distance, std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(corner.point.isApprox(Eigen::Vector3d(2, 1, 1), 1e-12));
  const SurfacePoint edge = surface.Closest({3, 2, 0.5});
  EXPECT_NEAR(edge.signed_distance, std::sqrt(2.0), 1e-12);
  const SurfacePoint inside = surface.Closest({1.9, 0.5, 0.5});
  EXPECT_NEAR(inside.signed_distance, -0.1, 1e-12);
  EXPECT_TRUE(inside.direction.isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  // Just outside a corner along the diagonal: the face normals of the three faces all
  // see it on the inside of one plane or another; the pseudo-normal gets it right.
  const SurfacePoint near_corner = surface.Closest({2 + 1e-6, 1 + 1e-6, 1 + 1e-6});
  EXPECT_GT(near_corner.signed_distance, 0.0);
  const SurfacePoint inside_corner = surface.Closest({2 - 1e-6, 1 - 1e-6, 1 - 1e-6});
  EXPECT_LT(inside_corner.signed_distance, 0.0);
}

TEST(MeshSurfaceTest, EqualsBruteForceAndTheSignMatchesTheInside) {
  // The irregular blob: every query's KD-tree answer equals the brute force over all
  // faces and geometry's DistanceToSurface; points 0.1 mm off a face centre along its
  // normal get the sign of the side they are on.
  const TriangleMesh mesh = Blob({0.05, 0.03, 0.02}, 24, 32, 0.2);
  const MeshSurface surface(mesh);
  ASSERT_TRUE(surface.closed());
  std::mt19937 rng(7);
  int inside = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p(Uniform(rng, -0.07, 0.07), Uniform(rng, -0.05, 0.05),
                            Uniform(rng, -0.04, 0.04));
    const SurfacePoint fast = surface.Closest(p);
    const SurfacePoint slow = surface.ClosestBruteForce(p);
    ASSERT_NEAR(fast.distance, slow.distance, 1e-15) << p.transpose();
    ASSERT_EQ(fast.signed_distance < 0, slow.signed_distance < 0);
    ASSERT_NEAR(fast.distance, DistanceToSurface(mesh, p), 1e-15);
    ASSERT_NEAR(fast.direction.norm(), 1.0, 1e-12);
    inside += fast.signed_distance < 0;
  }
  EXPECT_GT(inside, 100);
  // Points pushed along the outward normal of a face centre by +-1 mm.
  for (int f = 0; f < mesh.faces.cols(); f += 7) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f));
    const Eigen::Vector3d b = mesh.vertices.col(mesh.faces(1, f));
    const Eigen::Vector3d c = mesh.vertices.col(mesh.faces(2, f));
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    const Eigen::Vector3d centre = (a + b + c) / 3.0;
    EXPECT_GT(surface.Closest(centre + 1e-4 * n).signed_distance, 0.0) << f;
    EXPECT_LT(surface.Closest(centre - 1e-4 * n).signed_distance, 0.0) << f;
  }
}

TEST(MeshSurfaceTest, RejectsAMeshWithoutFacesOrWithBadIndices) {
  TriangleMesh empty;
  empty.vertices = Eigen::Matrix3Xd::Zero(3, 3);
  EXPECT_THROW(MeshSurface{empty}, Error);
  TriangleMesh bad = empty;
  bad.faces = Eigen::Matrix3Xi(3, 1);
  bad.faces << 0, 1, 3;
  EXPECT_THROW(MeshSurface{bad}, Error);
  TriangleMesh open = Box({0, 0, 0}, {1, 1, 1});
  open.faces.conservativeResize(3, 11);
  EXPECT_FALSE(MeshSurface(open).closed());
}

}  // namespace
}  // namespace hoikit
