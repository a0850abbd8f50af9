#include "hoikit/metrics/interaction.h"

#include <gtest/gtest.h>

#include "hoikit/metrics/nearest_neighbor.h"
#include "hoikit/testing/meshes.h"
#include "hoikit/testing/random.h"

namespace hoikit {
namespace {

TEST(InteractionField, MatchesClampedBruteForceOnRandomData) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Matrix3Xd a = testing::RandomPoints(rng, 778, 0.2);
    const Eigen::Matrix3Xd b = testing::RandomPoints(rng, 300 + trial, 0.05);
    const Eigen::VectorXd f = InteractionField(a, b, 0.1);
    const Eigen::VectorXd brute = BruteForceNearestDistances(a, b).cwiseMin(0.1);
    for (int i = 0; i < a.cols(); ++i) ASSERT_NEAR(f[i], brute[i], 1e-15);
  }
  Eigen::VectorXd p(2), g(2);
  p << 0.01, 0.03;
  g << 0.02, 0.0;
  EXPECT_NEAR(FieldError(p, g), 0.02, 1e-15);
}

// Worked by hand: object [1, 21]^3 mm; lattice centres at multiples of 5 mm inside it:
// 5, 10, 15, 20 per axis (64 voxels, 8e-6 m^3 = its volume). The hand box
// [11, 31] x [1.5, 20.5]^2 mm contains x in {15, 20}: 2 * 4 * 4 = 32 voxels = 4e-6 m^3.
// Its four corners at x = 11 mm are inside the object, 0.5 mm from its y / z faces.
TEST(EvaluateInteraction, OverlappingBoxes) {
  const TriangleMesh object =
      testing::Box(Eigen::Vector3d::Constant(0.001), Eigen::Vector3d::Constant(0.021));
  const TriangleMesh hand = testing::Box(Eigen::Vector3d(0.011, 0.0015, 0.0015),
                                         Eigen::Vector3d(0.031, 0.0205, 0.0205));
  EXPECT_EQ(ObjectVoxelCentres(object, 0.005, Eigen::Vector3d::Constant(-1),
                               Eigen::Vector3d::Constant(1))
                .size(),
            64u);
  const InteractionResult r = EvaluateInteraction(hand, object);
  EXPECT_NEAR(r.penetration_volume, 4e-6, 1e-18);
  EXPECT_EQ(r.hand_vertices_inside, 4);
  EXPECT_NEAR(r.penetration_depth, 0.0005, 1e-15);
  EXPECT_TRUE(r.contact);
  EXPECT_TRUE(r.collision);
}

TEST(EvaluateInteraction, ContactWithoutCollisionAndSummary) {
  const TriangleMesh object =
      testing::Box(Eigen::Vector3d::Constant(0.001), Eigen::Vector3d::Constant(0.021));
  // 3 mm from the object's x = 21 mm face and its corner vertices.
  const TriangleMesh touching = testing::Box(Eigen::Vector3d(0.024, 0.001, 0.001),
                                             Eigen::Vector3d(0.044, 0.021, 0.021));
  const TriangleMesh far =
      testing::Box(Eigen::Vector3d(0.1, 0.1, 0.1), Eigen::Vector3d(0.12, 0.12, 0.12));
  const InteractionResult a = EvaluateInteraction(touching, object);
  EXPECT_TRUE(a.contact);
  EXPECT_FALSE(a.collision);
  EXPECT_EQ(a.penetration_volume, 0.0);
  const InteractionResult b = EvaluateInteraction(far, object);
  EXPECT_FALSE(b.contact);
  const InteractionSummary s = SummariseInteractions({a, b});
  EXPECT_EQ(s.contact_ratio, 0.5);
  EXPECT_EQ(s.collision_ratio, 0.0);
}

TEST(EvaluateInteraction, ContactMatchesBruteForce) {
  std::mt19937 rng(4);
  const TriangleMesh object = testing::Octahedron(0.05);
  for (int trial = 0; trial < 20; ++trial) {
    TriangleMesh hand = testing::Box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    hand.vertices = testing::RandomPoints(rng, 8, 0.08);
    hand.faces = testing::Box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()).faces;
    const InteractionResult r = EvaluateInteraction(hand, object);
    const Eigen::VectorXd d = BruteForceNearestDistances(hand.vertices, object.vertices);
    int expected = 0;
    for (int i = 0; i < 8; ++i) {
      const bool inside = hand.vertices.col(i).lpNorm<1>() < 0.05;
      if (inside || d[i] < 0.005) ++expected;
    }
    EXPECT_EQ(r.hand_vertices_in_contact, expected);
  }
}

}  // namespace
}  // namespace hoikit
