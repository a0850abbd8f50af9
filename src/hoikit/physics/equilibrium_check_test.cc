#include "hoikit/physics/equilibrium_check.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "hoikit/physics/grasp_test_world.h"

namespace hoikit {
namespace {

using testing::Angles;
using testing::GraspWorld;
using testing::MakeGraspSteps;

// Readings that balance: no residual beyond the noise, and the friction each contact
// needs is the weight's in-plane part over the normal forces, well under the pads'.
// (A 6 N squeeze: with 4 N the pinky's force nearly vanishes when the weight pulls
// sideways, and the noise would make it read 0, a lost contact.)
TEST(EquilibriumCheck, BalancedReadingsPass) {
  GraspWorld w;
  w.squeeze_n = 6.0;
  w.noise_n = 0.02;
  w.angles_rad = Angles(20, 2 * std::numbers::pi);
  std::mt19937 rng(1);
  const EquilibriumCheck check = CheckEquilibrium(MakeGraspSteps(w, &rng), w.body);
  ASSERT_EQ(check.steps.size(), 20u);
  EXPECT_EQ(check.inconsistent, 0);
  EXPECT_LT(check.max_residual_sigma, 4.0);
  EXPECT_GT(check.max_friction_needed, 0.05);  // the weight sideways at 90 degrees
  EXPECT_LT(check.max_friction_needed, 0.5);
  // Without noise the residual vanishes.
  w.noise_n = 0;
  const EquilibriumCheck exact = CheckEquilibrium(MakeGraspSteps(w, &rng), w.body);
  for (const StepEquilibrium& s : exact.steps) {
    EXPECT_LT(s.residual_force_n.norm(), 1e-12);
    EXPECT_LT(s.residual_torque_nm.norm(), 1e-12);
  }
}

// Tracked normals tilt by a few tenths of a degree: friction must not "balance" the
// normal forces through that tilt (it would take hundreds of times the normal force).
TEST(EquilibriumCheck, TiltedNormalsNeedNoHugeFriction) {
  GraspWorld w;
  w.squeeze_n = 6.0;
  w.noise_n = 0.02;
  w.angles_rad = Angles(20, 2 * std::numbers::pi);
  std::mt19937 rng(5);
  std::vector<GraspStep> steps = MakeGraspSteps(w, &rng);
  std::normal_distribution<double> tilt(0.0, 0.005);
  for (GraspStep& s : steps) {
    for (ContactReading& c : s.contacts) {
      c.normal_in_object = (c.normal_in_object + Eigen::Vector3d(tilt(rng), tilt(rng), 0))
                               .normalized();
    }
  }
  const EquilibriumCheck check = CheckEquilibrium(steps, w.body);
  EXPECT_EQ(check.inconsistent, 0);
  EXPECT_LT(check.max_friction_needed, 0.5);
  EXPECT_LT(check.max_residual_sigma, 4.0);
}

TEST(EquilibriumCheck, FlagsAMisreadStep) {
  GraspWorld w;
  w.squeeze_n = 6.0;
  w.noise_n = 0.02;
  w.angles_rad = Angles(20, 2 * std::numbers::pi);
  std::mt19937 rng(2);
  std::vector<GraspStep> steps = MakeGraspSteps(w, &rng);
  steps[7].contacts[2].normal_n += 0.3;  // 15 sigma
  const EquilibriumCheck check = CheckEquilibrium(steps, w.body);
  EXPECT_EQ(check.inconsistent, 1);
  EXPECT_TRUE(check.steps[7].misread);
  EXPECT_GT(check.steps[7].residual_sigma, 8);
  EXPECT_NEAR(std::abs(check.steps[7].residual_force_n.z()), 0.3, 0.1);
}

// Little squeeze: the weight sideways needs more friction than the pads have.
TEST(EquilibriumCheck, FlagsASlip) {
  GraspWorld w;
  w.squeeze_n = 0.8;
  w.angles_rad = {0.0, std::numbers::pi / 2};
  std::mt19937 rng(3);
  const EquilibriumCheck check = CheckEquilibrium(MakeGraspSteps(w, &rng), w.body);
  EXPECT_FALSE(check.steps[0].slipped);
  EXPECT_TRUE(check.steps[1].slipped) << check.steps[1].max_friction_needed;
  EXPECT_GT(check.steps[1].max_friction_needed, 0.8);
}

// The wrong mass: unbalanced wherever gravity has a part along the normals.
TEST(EquilibriumCheck, WrongMassShowsAsResidual) {
  GraspWorld w;
  w.noise_n = 0.02;
  w.angles_rad = {0.0, std::numbers::pi / 2, std::numbers::pi};
  std::mt19937 rng(4);
  MassProperties heavier = w.body;
  heavier.mass_kg *= 1.2;
  const EquilibriumCheck check = CheckEquilibrium(MakeGraspSteps(w, &rng), heavier);
  EXPECT_TRUE(check.steps[0].misread);
  EXPECT_FALSE(check.steps[1].misread);  // sideways: friction takes any weight
  EXPECT_TRUE(check.steps[2].misread);
}

}  // namespace
}  // namespace hoikit
