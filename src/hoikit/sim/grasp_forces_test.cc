#include "hoikit/sim/grasp_forces.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "hoikit/physics/com_from_forces.h"
#include "hoikit/sim/box_world.h"

namespace hoikit {
namespace {

std::vector<Contact> FlatGrasp() {
  return {
      {"thumb", {0, 0, -0.025}, {0, 0, 1}},
      {"index", {0.03, 0, 0.025}, {0, 0, -1}},
      {"middle", {0, 0, 0.025}, {0, 0, -1}},
      {"pinky", {-0.03, 0.004, 0.025}, {0, 0, -1}},
  };
}

// At every step of the default world the contact forces balance gravity: the net
// force is -m g and the net moment about the centre of mass is zero; the normal
// forces push (the grasp never needs a finger to pull), and the readings are the
// normal components within a few sigma of sensor noise.
TEST(GraspForces, BalanceGravityAtEveryStep) {
  BoxWorldOptions options;
  options.lens.width = 320;
  options.lens.height = 180;
  const BoxWorld world = MakeBoxWorld(options);
  const MassProperties& mass = world.object.mass;
  ASSERT_EQ(world.forces.size(), 20u);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector3d g_in_object =
        world.box_from_object[k].RotationMatrix().transpose() *
        Eigen::Vector3d(0, 0, -options.forces.gravity);
    Eigen::Vector3d force = mass.mass_kg * g_in_object;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (int f = 0; f < 4; ++f) {
      const Eigen::Vector3d& fi = world.forces[k].force_in_object[f];
      force += fi;
      moment += (world.contacts[k][f].point_in_object - mass.com_in_object).cross(fi);
      EXPECT_GT(world.forces[k].normal_n[f], 0.2) << "step " << k << " finger " << f;
      EXPECT_NEAR(world.forces[k].reading_n[f], world.forces[k].normal_n[f],
                  6 * options.forces.noise_n);
    }
    EXPECT_LT(force.norm(), 1e-9) << "step " << k;
    EXPECT_LT(moment.norm(), 1e-10) << "step " << k;
  }
}

// The squeeze is internal: doubling it changes no net force or moment, only the
// normal forces.
TEST(GraspForces, SqueezeIsInternal) {
  const MassProperties mass{0.2, Eigen::Vector3d(0.01, -0.005, 0.002),
                            Eigen::Matrix3d::Identity() * 1e-4};
  const std::vector<Contact> contacts = FlatGrasp();
  GraspForceOptions a, b;
  a.noise_n = b.noise_n = 0;
  b.squeeze_n = 2 * a.squeeze_n;
  Rng rng(1);
  const Eigen::Vector3d down = Eigen::Vector3d(0.3, -0.2, -1).normalized();
  const GraspForces fa = SolveGraspForces(contacts, mass, down, a, &rng);
  const GraspForces fb = SolveGraspForces(contacts, mass, down, b, &rng);
  Eigen::Vector3d da = Eigen::Vector3d::Zero(), db = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) {
    da += fa.force_in_object[i];
    db += fb.force_in_object[i];
  }
  EXPECT_LT((da - db).norm(), 1e-12);
  EXPECT_GT(fb.normal_n[0], fa.normal_n[0] + 1.0);
}

// Springs: a thumb without tangential stiffness carries no friction, and the stiff
// fingers share the shear; the minimum-norm model gives the thumb about a quarter.
TEST(GraspForces, SpringsShareTheShearByStiffness) {
  const MassProperties mass{0.15, Eigen::Vector3d(0.002, -0.001, 0.0),
                            Eigen::Matrix3d::Identity() * 1e-4};
  const Eigen::Vector3d sideways = Eigen::Vector3d(1, 0, -0.2).normalized();
  GraspForceOptions options;
  options.noise_n = 0;
  options.thumb_tangential_stiffness = 0;
  Rng rng(1);
  const GraspForces free_thumb =
      SolveGraspForces(FlatGrasp(), mass, sideways, options, &rng);
  const Eigen::Vector3d& thumb = free_thumb.force_in_object[0];
  EXPECT_LT(thumb.head<2>().norm(), 1e-12);  // along its normal only
  Eigen::Vector3d total = mass.mass_kg * options.gravity * sideways;
  for (const Eigen::Vector3d& f : free_thumb.force_in_object) total += f;
  EXPECT_LT(total.norm(), 1e-12);
  const double shear = mass.mass_kg * options.gravity * sideways.head<2>().norm();
  options.thumb_tangential_stiffness = options.finger_tangential_stiffness;
  const GraspForces stiff_thumb =
      SolveGraspForces(FlatGrasp(), mass, sideways, options, &rng);
  EXPECT_GT(stiff_thumb.force_in_object[0].head<2>().norm(), 0.15 * shear);
  options.model = ContactModel::kMinimumNorm;
  const GraspForces min_norm =
      SolveGraspForces(FlatGrasp(), mass, sideways, options, &rng);
  EXPECT_GT(min_norm.force_in_object[0].head<2>().norm(), 0.15 * shear);
  // The preload is the thumb's push: the fingers' normal forces add up to it (plus
  // the weight's normal part).
  double fingers = 0;
  for (int i = 1; i < 4; ++i) fingers += free_thumb.normal_n[i];
  EXPECT_NEAR(fingers - free_thumb.normal_n[0],
              mass.mass_kg * options.gravity * sideways.z(), 1e-12);
  EXPECT_NEAR(free_thumb.normal_n[0], options.squeeze_n, 0.1);
}

TEST(MassModel, CentreOfMassAndInertiaFromBars) {
  ModularObjectOptions options;
  options.num_bars = 0;
  const ModularObject empty = MakeModularObject(options, 1);
  EXPECT_DOUBLE_EQ(empty.mass.mass_kg, options.shell_mass_kg);
  EXPECT_LT(empty.mass.com_in_object.norm(), 1e-15);
  options.num_bars = 6;
  const ModularObject loaded = MakeModularObject(options, 1);
  EXPECT_EQ(loaded.filled.size(), 6u);
  EXPECT_GT(loaded.mass.mass_kg, empty.mass.mass_kg);
  // Inertia is symmetric positive definite and obeys the triangle inequality.
  const Eigen::Matrix3d& i = loaded.mass.inertia_about_com;
  EXPECT_LT((i - i.transpose()).norm(), 1e-15);
  const Eigen::Vector3d d =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(i).eigenvalues();
  EXPECT_GT(d.minCoeff(), 0);
  EXPECT_LE(d.maxCoeff(), d.sum() - d.maxCoeff() + 1e-15);
}

// The readings of `steps` steps from `first` with the world's true contacts.
std::vector<GraspStep> TrueGraspSteps(const BoxWorld& world, int first, int steps) {
  std::vector<GraspStep> out;
  for (int k = first; k < first + steps; ++k) {
    GraspStep step;
    step.step = k;
    step.gravity_in_object = world.box_from_object[k].RotationMatrix().transpose() *
                             Eigen::Vector3d(0, 0, -world.options.forces.gravity);
    for (int f = 0; f < 4; ++f) {
      const Contact& c = world.contacts[k][f];
      step.contacts.push_back(
          {c.finger, c.point_in_object, c.normal_in_object, world.forces[k].reading_n[f]});
    }
    out.push_back(step);
  }
  return out;
}

// The estimate from the forces on the springs' readings (not the estimator's own
// model) of three configurations over the thesis' 20 x 18 degree sequence: the mass
// and the CoM along the finger line are identifiable, within 3 mm (and 5 g) of the
// truth, and 1-sigma covers the error in two of three configurations at least.
TEST(ComFromForces, RecoversTheBoxWorldsCentreOfMass) {
  int covered = 0;
  for (const int seed : {1, 2, 3}) {
    BoxWorldOptions options;
    options.seed = seed;
    options.lens.width = 160;
    options.lens.height = 90;
    const BoxWorld world = MakeBoxWorld(options);
    const ComFromForces e = EstimateComFromForces(TrueGraspSteps(world, 0, 20));
    ASSERT_TRUE(e.components[0].identifiable) << e.components[0].reason;
    ASSERT_TRUE(e.components[1].identifiable) << e.components[1].reason;
    EXPECT_FALSE(e.components[2].identifiable);
    EXPECT_NEAR(e.components[0].value, world.object.mass.mass_kg, 0.005);
    const double truth = e.InFingerAxes(world.object.mass.com_in_object).x();
    const double error = e.components[1].value - truth;
    EXPECT_LT(std::abs(error), 0.003) << "seed " << seed;
    covered += std::abs(error) <= e.components[1].sigma ? 1 : 0;
  }
  EXPECT_GE(covered, 2);
}

// Three steps 0.1 degree apart: the CoM's height (along gravity) is not identifiable
// even when the thumb is assumed to carry no shear along the line.
TEST(ComFromForces, BoxWorldWithoutRotationLeavesTheHeightOpen) {
  BoxWorldOptions options;
  options.steps = 3600;
  options.lens.width = 160;
  options.lens.height = 90;
  const BoxWorld world = MakeBoxWorld(options);
  ComFromForcesOptions o;
  o.thumb_shear_along = ThumbShear::kNone;
  const ComFromForces e = EstimateComFromForces(TrueGraspSteps(world, 0, 3), o);
  EXPECT_TRUE(e.components[0].identifiable) << e.components[0].reason;
  EXPECT_FALSE(e.components[3].identifiable);
  EXPECT_EQ(e.components[3].value, 0.0);
  EXPECT_NE(e.components[3].reason.find("exceeds"), std::string::npos) << e.components[3].reason;
}

}  // namespace
}  // namespace hoikit
