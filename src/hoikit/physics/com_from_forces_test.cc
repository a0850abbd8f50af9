#include "hoikit/physics/com_from_forces.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "hoikit/core/error.h"
#include "hoikit/physics/grasp_test_world.h"

namespace hoikit {
namespace {

using testing::Angles;
using testing::GraspWorld;
using testing::MakeGraspSteps;


ComFromForcesOptions Model(ThumbShear along, ThumbShear across) {
  ComFromForcesOptions o;
  o.thumb_shear_along = along;
  o.thumb_shear_across = across;
  return o;
}

// Noise-free readings of a thumb that pushes along its normal only: under the
// matching model the mass and all three CoM components come back exactly, in finger
// axes that are the object's (the fingers lie along x on the +z face).
TEST(ComFromForces, ExactUnderItsContactModel) {
  GraspWorld w;
  w.angles_rad = Angles(20, 2 * std::numbers::pi);
  std::mt19937 rng(1);
  const ComFromForces e = EstimateComFromForces(
      MakeGraspSteps(w, &rng), Model(ThumbShear::kNone, ThumbShear::kNone));
  ASSERT_EQ(e.components.size(), 4u);
  EXPECT_EQ(e.rank, 4);
  EXPECT_GT(e.condition_number, 1.0);
  EXPECT_TRUE(e.undetermined.empty());
  EXPECT_LT((e.finger_axes - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(e.components[0].value, w.body.mass_kg, 1e-12);
  for (int j = 0; j < 3; ++j) {
    EXPECT_TRUE(e.components[1 + j].identifiable) << e.components[1 + j].reason;
    EXPECT_NEAR(e.components[1 + j].value, w.body.com_in_object(j), 1e-12) << j;
  }
  ASSERT_TRUE(e.ComInObject().has_value());
  EXPECT_LT((*e.ComInObject() - w.body.com_in_object).norm(), 1e-12);
}

// A thumb carrying a share of the shear along the finger line: the CoM's height above
// the fingers' plane trades off against that share -- the proportional model says so
// and still gives m, c_along and c_across exactly; the no-shear model is biased in
// the height by 2 h b (the thumb's contact is 2 h = 0.05 m below the fingers' plane).
// With any friction at the thumb only the mass is determined.
TEST(ComFromForces, ThumbShearHidesTheHeight) {
  GraspWorld w;
  w.angles_rad = Angles(20, 2 * std::numbers::pi);
  w.thumb_shear_share = 0.2;
  std::mt19937 rng(2);
  const std::vector<GraspStep> steps = MakeGraspSteps(w, &rng);
  const ComFromForces p =
      EstimateComFromForces(steps, Model(ThumbShear::kProportional, ThumbShear::kNone));
  EXPECT_FALSE(p.components[3].identifiable);
  EXPECT_NE(p.components[3].reason.find("not determined"), std::string::npos);
  ASSERT_EQ(p.undetermined.size(), 1u);
  EXPECT_NE(p.undetermined[0].find("m*com_height ~ thumb_shear_along"), std::string::npos)
      << p.undetermined[0];
  EXPECT_NEAR(p.components[0].value, w.body.mass_kg, 1e-12);
  EXPECT_NEAR(p.components[1].value, w.body.com_in_object.x(), 1e-12);
  EXPECT_NEAR(p.components[2].value, w.body.com_in_object.y(), 1e-12);
  EXPECT_FALSE(p.ComInObject().has_value());
  const ComFromForces none =
      EstimateComFromForces(steps, Model(ThumbShear::kNone, ThumbShear::kNone));
  EXPECT_NEAR(none.components[3].value - w.body.com_in_object.z(), 2 * 0.025 * 0.2, 1e-4);
  const ComFromForces free =
      EstimateComFromForces(steps, Model(ThumbShear::kFree, ThumbShear::kFree));
  EXPECT_TRUE(free.components[0].identifiable);
  for (int j = 1; j < 4; ++j) EXPECT_FALSE(free.components[j].identifiable);
}

// No thumb shear along the line and any across it determines the mass, the CoM along
// the line and its height, not across the line -- exactly so for fingers in a line,
// whose moment about it the thumb's shear holds. The default (an unknown share along
// the line) leaves the height open too.
TEST(ComFromForces, FingersInALineLeaveAcrossOpen) {
  GraspWorld w;
  w.fingers_in_line = true;
  w.angles_rad = Angles(20, 2 * std::numbers::pi);
  std::mt19937 rng(6);
  const std::vector<GraspStep> steps = MakeGraspSteps(w, &rng);
  const ComFromForces e =
      EstimateComFromForces(steps, Model(ThumbShear::kNone, ThumbShear::kFree));
  EXPECT_TRUE(e.components[0].identifiable);
  EXPECT_TRUE(e.components[1].identifiable);
  EXPECT_FALSE(e.components[2].identifiable);
  EXPECT_TRUE(e.components[3].identifiable);
  EXPECT_NEAR(e.components[1].value, w.body.com_in_object.x(), 1e-12);
  EXPECT_NEAR(e.components[3].value, w.body.com_in_object.z(), 1e-12);
  const ComFromForces d = EstimateComFromForces(steps);
  EXPECT_TRUE(d.components[0].identifiable);
  EXPECT_TRUE(d.components[1].identifiable);
  EXPECT_FALSE(d.components[2].identifiable);
  EXPECT_FALSE(d.components[3].identifiable);
  EXPECT_NEAR(d.components[1].value, w.body.com_in_object.x(), 1e-12);
}

// One orientation: the CoM's component along gravity (here the height) is not
// determined; a rotation of 1.5 degrees determines it only with a 1-sigma far beyond
// the limit, and no number is given.
TEST(ComFromForces, TooLittleRotationIsNotIdentifiable) {
  GraspWorld w;
  w.fingers_in_line = true;
  w.noise_n = 0.02;
  w.angles_rad = std::vector<double>(5, 0.0);  // g along -z every time
  std::mt19937 rng(3);
  const ComFromForcesOptions o = Model(ThumbShear::kNone, ThumbShear::kFree);
  const ComFromForces still = EstimateComFromForces(MakeGraspSteps(w, &rng), o);
  EXPECT_TRUE(still.components[0].identifiable);
  EXPECT_TRUE(still.components[1].identifiable);
  EXPECT_FALSE(still.components[3].identifiable);
  EXPECT_EQ(still.condition_number, 0.0);
  EXPECT_NE(still.components[3].reason.find("not determined"), std::string::npos);

  w.angles_rad = Angles(4, 2 * std::numbers::pi / 180);  // 1.5 degrees in all
  const ComFromForces small = EstimateComFromForces(MakeGraspSteps(w, &rng), o);
  EXPECT_EQ(small.rank, still.rank + 1);  // the height is determined, if poorly
  EXPECT_GT(small.determined_condition_number, 20 * still.determined_condition_number)
      << small.determined_condition_number << " vs " << still.determined_condition_number;
  EXPECT_FALSE(small.components[3].identifiable);
  EXPECT_NE(small.components[3].reason.find("exceeds"), std::string::npos)
      << small.components[3].reason;
  EXPECT_GT(small.components[3].sigma, 0.003);
  EXPECT_EQ(small.components[3].value, 0.0);
}

// With sensor noise the errors match the reported covariance: over many sequences,
// the normalised errors of m and the three CoM components scatter with a standard
// deviation near 1.
TEST(ComFromForces, CovarianceMatchesTheScatter) {
  GraspWorld w;
  w.noise_n = 0.02;
  w.angles_rad = Angles(20, 2 * std::numbers::pi);
  ComFromForcesOptions o = Model(ThumbShear::kNone, ThumbShear::kNone);
  o.contact_sigma_m = 0;  // the points are exact here
  o.normal_sigma_rad = 0;
  o.inflate_by_residual = false;
  std::mt19937 rng(4);
  Eigen::Vector4d sum_sq = Eigen::Vector4d::Zero();
  const Eigen::Vector4d truth(w.body.mass_kg, w.body.com_in_object.x(),
                              w.body.com_in_object.y(), w.body.com_in_object.z());
  const int trials = 300;
  for (int t = 0; t < trials; ++t) {
    const ComFromForces e = EstimateComFromForces(MakeGraspSteps(w, &rng), o);
    for (int j = 0; j < 4; ++j) {
      ASSERT_TRUE(e.components[j].identifiable) << e.components[j].reason;
      const double z = (e.components[j].value - truth(j)) / e.components[j].sigma;
      sum_sq(j) += z * z;
    }
  }
  for (int j = 0; j < 4; ++j) {
    const double rms = std::sqrt(sum_sq(j) / trials);
    EXPECT_GT(rms, 0.85) << j;
    EXPECT_LT(rms, 1.15) << j;
  }
}

TEST(ComFromForces, NeedsTheOpposingContact) {
  GraspWorld w;
  w.angles_rad = Angles(3, 1.0);
  std::mt19937 rng(5);
  ComFromForcesOptions o;
  o.opposing_contact = "ring";
  EXPECT_THROW(EstimateComFromForces(MakeGraspSteps(w, &rng), o), Error);
  const ComFromForces none = EstimateComFromForces({}, {});
  EXPECT_FALSE(none.AnyIdentifiable());
}

}  // namespace
}  // namespace hoikit
