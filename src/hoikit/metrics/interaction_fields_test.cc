#include "hoikit/metrics/interaction_fields.h"

#include <gtest/gtest.h>

#include <random>

#include "hoikit/metrics/nearest_neighbor.h"
#include "hoikit/testing/random.h"

namespace hoikit {
namespace {

TEST(InteractionFieldsTest, TheSixFieldsEqualBruteForce) {
  std::mt19937 rng(31);
  std::map<char, Eigen::Matrix3Xd> meshes = {{'r', testing::RandomPoints(rng, 778, 0.05)},
                                             {'l', testing::RandomPoints(rng, 778, 0.05)},
                                             {'t', testing::RandomPoints(rng, 500, 0.08)},
                                             {'o', testing::RandomPoints(rng, 2000, 0.1)}};
  meshes['l'].colwise() += Eigen::Vector3d(0.1, 0, 0);
  const auto fields = ComputeInteractionFields(meshes);
  ASSERT_EQ(fields.size(), 6u);
  for (const auto& [from, to] : kInteractionFieldPairs) {
    const std::string name{from, to};
    const Eigen::VectorXd truth = BruteForceNearestDistances(meshes[from], meshes[to]);
    ASSERT_EQ(fields.at(name).size(), meshes[from].cols()) << name;
    EXPECT_LE((fields.at(name) - truth).cwiseAbs().maxCoeff(), 1e-12) << name;
  }
}

TEST(InteractionFieldsTest, ClosedFormDistancesClampAndMissingMeshes) {
  // Two points on the x axis against one at the origin: distances 1 and 2.
  Eigen::Matrix3Xd r(3, 2), t = Eigen::Matrix3Xd::Zero(3, 1);
  r << 1, 2, 0, 0, 0, 0;
  const auto fields = ComputeInteractionFields({{'r', r}, {'t', t}});
  ASSERT_EQ(fields.size(), 2u);  // rt and tr only: no l or o
  EXPECT_DOUBLE_EQ(fields.at("rt")[0], 1.0);
  EXPECT_DOUBLE_EQ(fields.at("rt")[1], 2.0);
  EXPECT_DOUBLE_EQ(fields.at("tr")[0], 1.0);
  const auto clamped = ComputeInteractionFields({{'r', r}, {'t', t}}, 1.5);
  EXPECT_DOUBLE_EQ(clamped.at("rt")[1], 1.5);
}

}  // namespace
}  // namespace hoikit
