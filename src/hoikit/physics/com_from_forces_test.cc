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

constexpr double kPi = std::numbers::pi;

ComFromForcesOptions Model(ThumbShear shear) {
  ComFromForcesOptions o;
  o.thumb_shear = shear;
  return o;
}

// Noise-free readings of a thumb that pushes along its normal only: under the
// matching model the mass and all three CoM components come back exactly.
TEST(ComFromForces, ExactUnderItsContactModel) {
  GraspWorld w;
  w.angles_rad = Angles(20, 2 * kPi);
  std::mt19937 rng(1);
  const ComFromForces e =
      EstimateComFromForces(MakeGraspSteps(w, &rng), Model(ThumbShear::kNone));
  ASSERT_EQ(e.components.size(), 4u);
  EXPECT_EQ(e.rank, 4);
  EXPECT_GT(e.condition_number, 1.0);
  EXPECT_TRUE(e.undetermined.empty());
  EXPECT_NEAR(e.components[0].value, w.body.mass_kg, 1e-12);
  for (int j = 0; j < 3; ++j) {
    EXPECT_TRUE(e.components[1 + j].identifiable) << e.components[1 + j].reason;
    EXPECT_NEAR(e.components[1 + j].value, w.body.com_in_object(j), 1e-12) << j;
  }
}

// A thumb carrying a share of the shear: the CoM's height above the fingers' plane
// trades off against that share -- the proportional model says so and still gives
// m, c_x and c_y exactly; the frictionless-thumb model is biased in c_z by 2 h a
// (h = 0.025 m: the thumb's contact is 2 h below the fingers' plane).
TEST(ComFromForces, ThumbShearHidesTheHeight) {
  GraspWorld w;
  w.angles_rad = Angles(20, 2 * kPi);
  w.thumb_shear_share = 0.2;
  std::mt19937 rng(2);
  const std::vector<GraspStep> steps = MakeGraspSteps(w, &rng);
  const ComFromForces p = EstimateComFromForces(steps, Model(ThumbShear::kProportional));
  EXPECT_FALSE(p.components[3].identifiable);
  EXPECT_NE(p.components[3].reason.find("not determined"), std::string::npos);
  EXPECT_FALSE(p.undetermined.empty());
  EXPECT_NE(p.undetermined[0].find("m*com_z"), std::string::npos) << p.undetermined[0];
  EXPECT_NEAR(p.components[0].value, w.body.mass_kg, 1e-12);
  EXPECT_NEAR(p.components[1].value, w.body.com_in_object.x(), 1e-12);
  EXPECT_NEAR(p.components[2].value, w.body.com_in_object.y(), 1e-12);
  const ComFromForces none = EstimateComFromForces(steps, Model(ThumbShear::kNone));
  EXPECT_NEAR(none.components[3].value - w.body.com_in_object.z(), 2 * 0.025 * 0.2, 1e-4);
  // Any friction at the thumb: only the mass is determined.
  const ComFromForces free = EstimateComFromForces(steps, Model(ThumbShear::kFree));
  EXPECT_TRUE(free.components[0].identifiable);
  for (int j = 1; j < 4; ++j) EXPECT_FALSE(free.components[j].identifiable);
}

// One orientation: the CoM's component along gravity is not determined; a few degrees
// of rotation determine it only with a 1-sigma far beyond the limit.
TEST(ComFromForces, TooLittleRotationIsNotIdentifiable) {
  GraspWorld w;
  w.noise_n = 0.02;
  w.angles_rad = std::vector<double>(5, 0.0);  // g along -z every time
  std::mt19937 rng(3);
  const ComFromForces still = EstimateComFromForces(MakeGraspSteps(w, &rng), {});
  EXPECT_TRUE(still.components[0].identifiable);
  EXPECT_TRUE(still.components[1].identifiable);
  EXPECT_TRUE(still.components[2].identifiable);
  EXPECT_FALSE(still.components[3].identifiable);
  EXPECT_EQ(still.rank, 3);
  EXPECT_EQ(still.condition_number, 0.0);
  EXPECT_NE(still.components[3].reason.find("not determined"), std::string::npos);

  w.angles_rad = Angles(4, 2 * kPi / 180);  // 1.5 degrees in all
  const ComFromForces small = EstimateComFromForces(MakeGraspSteps(w, &rng), {});
  EXPECT_EQ(small.rank, 4);
  EXPECT_FALSE(small.components[3].identifiable);
  EXPECT_NE(small.components[3].reason.find("exceeds"), std::string::npos)
      << small.components[3].reason;
  EXPECT_GT(small.components[3].sigma, 0.003);
  EXPECT_EQ(small.components[3].value, 0.0);  // no number given
}

// With sensor noise the errors match the reported covariance: over many sequences,
// the normalised errors of m, c_x, c_y, c_z have a standard deviation near 1.
TEST(ComFromForces, CovarianceMatchesTheScatter) {
  GraspWorld w;
  w.noise_n = 0.02;
  w.angles_rad = Angles(20, 2 * kPi);
  ComFromForcesOptions o;
  o.contact_sigma_m = 0;  // the points are exact here
  o.normal_sigma_rad = 0;
  o.inflate_by_residual = false;
  std::mt19937 rng(4);
  Eigen::Vector4d sum_sq = Eigen::Vector4d::Zero();
  const int trials = 300;
  for (int t = 0; t < trials; ++t) {
    const ComFromForces e = EstimateComFromForces(MakeGraspSteps(w, &rng), o);
    const Eigen::Vector4d truth(w.body.mass_kg, w.body.com_in_object.x(),
                                w.body.com_in_object.y(), w.body.com_in_object.z());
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
