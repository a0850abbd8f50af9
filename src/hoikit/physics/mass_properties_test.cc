#include "hoikit/physics/mass_properties.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "hoikit/physics/primitives.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/random.h"

namespace hoikit {
namespace {

constexpr double kClosedFormRel = 1e-12;

// A cube of side a about one of its corners: I = m a^2 [2/3 on the diagonal, -1/4 off].
TEST(MassProperties, ParallelAxisToACorner) {
  const double a = 0.03, m = 0.2;
  const MassProperties cube =
      CuboidOfMass(Eigen::Vector3d::Constant(a), m, Eigen::Vector3d::Constant(a / 2));
  Eigen::Matrix3d truth = Eigen::Matrix3d::Constant(-0.25 * m * a * a);
  truth.diagonal().setConstant(2.0 / 3.0 * m * a * a);
  const Eigen::Matrix3d about_corner = InertiaAboutPoint(cube, Eigen::Vector3d::Zero());
  EXPECT_LT((about_corner - truth).norm() / truth.norm(), kClosedFormRel);
}

// ExpressIn moves the centre and rotates the tensor; its inverse brings both back,
// and the tensor about any point agrees in both frames.
TEST(MassProperties, FrameChangeRoundTrip) {
  std::mt19937 rng(3);
  const MassProperties body{0.31, Eigen::Vector3d(0.01, -0.02, 0.003),
                            CuboidInertia(0.31, Eigen::Vector3d(0.1, 0.05, 0.02))};
  for (int trial = 0; trial < 10; ++trial) {
    const Rigid3d box_from_object(testing::RandomRotation(rng),
                                  testing::RandomPoints(rng, 1, 0.3).col(0));
    const MassProperties in_box = ExpressIn(box_from_object, body);
    const MassProperties back = ExpressIn(box_from_object.Inverse(), in_box);
    EXPECT_LT((back.com_in_object - body.com_in_object).norm(), 1e-15);
    EXPECT_LT((back.inertia_about_com - body.inertia_about_com).norm() /
                  body.inertia_about_com.norm(),
              kClosedFormRel);
    const Eigen::Vector3d p_in_object(0.05, 0.0, -0.01);
    const Eigen::Matrix3d r = box_from_object.RotationMatrix();
    const Eigen::Matrix3d about_p_in_box =
        InertiaAboutPoint(in_box, box_from_object * p_in_object);
    const Eigen::Matrix3d expected =
        r * InertiaAboutPoint(body, p_in_object) * r.transpose();
    EXPECT_LT((about_p_in_box - expected).norm() / expected.norm(), kClosedFormRel);
  }
}

// A cube with a cylindrical hole bored along z through its centre line offset in x,
// against the closed form assembled by hand: masses rho (a^3 - pi r^2 a), centre of
// mass shifted away from the hole, Steiner terms of both.
TEST(MassProperties, CompositeWithCavities) {
  const double a = 0.05, r = 0.008, rho = 1240, dx = 0.01;
  const MassProperties body =
      CombineParts({{CuboidOfDensity(Eigen::Vector3d::Constant(a), rho), false},
                    {CylinderOfDensity(r, a, rho, Eigen::Vector3d(dx, 0, 0)), true}});
  const double mc = rho * a * a * a, mh = rho * std::numbers::pi * r * r * a;
  const double m = mc - mh;
  const double cx = -mh * dx / m;
  EXPECT_LT(std::abs(body.mass_kg - m) / m, kClosedFormRel);
  EXPECT_LT((body.com_in_object - Eigen::Vector3d(cx, 0, 0)).norm(), kClosedFormRel * std::abs(cx));
  Eigen::Matrix3d truth = Eigen::Matrix3d::Zero();
  const double ic = mc * a * a / 6;  // cube about its centre, every axis
  truth(0, 0) = ic + mc * 0 - (mh * (3 * r * r + a * a) / 12);
  truth(1, 1) =
      ic + mc * cx * cx - (mh * (3 * r * r + a * a) / 12 + mh * (dx - cx) * (dx - cx));
  truth(2, 2) = ic + mc * cx * cx - (mh * r * r / 2 + mh * (dx - cx) * (dx - cx));
  EXPECT_LT((body.inertia_about_com - truth).norm() / truth.norm(), kClosedFormRel);
}

TEST(MassProperties, CavityLargerThanTheBodyIsRefused) {
  const std::string message = testing::ErrorMessage([] {
    CombineParts({{CuboidOfDensity(Eigen::Vector3d::Constant(0.01), 1000), false},
                  {CuboidOfDensity(Eigen::Vector3d::Constant(0.02), 1000), true}});
  });
  EXPECT_NE(message.find("cavities remove more"), std::string::npos) << message;
}

TEST(MassProperties, PrincipalAxesOfARotatedTensor) {
  std::mt19937 rng(11);
  const Eigen::Vector3d moments(1e-5, 3e-5, 3.5e-5);
  const Eigen::Matrix3d r = testing::RandomRotation(rng);
  const PrincipalInertia p = PrincipalAxes(r * moments.asDiagonal() * r.transpose());
  EXPECT_LT((p.moments - moments).norm() / moments.norm(), kClosedFormRel);
  EXPECT_NEAR(p.axes.determinant(), 1.0, 1e-12);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(std::abs(p.axes.col(k).dot(r.col(k))), 1.0, 1e-9);
}

TEST(MassProperties, CheckPhysicalRefusesImpossibleTensors) {
  MassProperties p{0.1, Eigen::Vector3d::Zero(),
                   Eigen::Vector3d(1e-5, 1e-5, 3e-5).asDiagonal()};
  EXPECT_NE(testing::ErrorMessage([&] { CheckPhysical(p, "t"); }).find("triangle"),
            std::string::npos);
  p.inertia_about_com(0, 1) = 1e-6;
  EXPECT_NE(testing::ErrorMessage([&] { CheckPhysical(p, "t"); }).find("symmetric"),
            std::string::npos);
  p.mass_kg = -1;
  EXPECT_NE(testing::ErrorMessage([&] { CheckPhysical(p, "t"); }).find("mass"),
            std::string::npos);
}

}  // namespace
}  // namespace hoikit
