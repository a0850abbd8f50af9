// DLT triangulation against known 3D points, with noise, far from the origin, and every
// failure reason; ray angles against known values.
#include "hoikit/geometry/triangulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/testing/matchers.h"
#include "hoikit/testing/random.h"

namespace hoikit {
namespace {

using testing::RandomUnitVector;
using testing::Uniform;
using Matrix34d = Eigen::Matrix<double, 3, 4>;

// cam_from_world of an OpenCV camera at `centre` whose z axis points at `target`.
Matrix34d LookAt(const Eigen::Vector3d& center, const Eigen::Vector3d& target,
                 std::mt19937& rng) {
  const Eigen::Vector3d z = (target - center).normalized();
  Eigen::Vector3d hint = RandomUnitVector(rng);
  while (std::abs(hint.dot(z)) > 0.9) {
    hint = RandomUnitVector(rng);
  }
  const Eigen::Vector3d x = z.cross(hint).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Matrix34d p;
  p.row(0) = Eigen::Vector4d(x.x(), x.y(), x.z(), -x.dot(center));
  p.row(1) = Eigen::Vector4d(y.x(), y.y(), y.z(), -y.dot(center));
  p.row(2) = Eigen::Vector4d(z.x(), z.y(), z.z(), -z.dot(center));
  return p;
}

Eigen::Vector2d Project(const Matrix34d& cam_from_world, const Eigen::Vector3d& point) {
  const Eigen::Vector3d x = cam_from_world.leftCols<3>() * point + cam_from_world.col(3);
  return x.head<2>() / x.z();
}

struct TriangulationScene {
  std::vector<Matrix34d> cams_from_world;
  std::vector<Eigen::Vector2d> observations;
  Eigen::Vector3d point;
};

// n cameras 1-3 m from `origin`, in a cone of half-angle 60 degrees around +z seen
// from the point, all looking at the origin; a point within 0.2 m of it.
TriangulationScene RandomScene(std::mt19937& rng, int n, const Eigen::Vector3d& origin,
                  double noise = 0.0) {
  TriangulationScene scene;
  std::normal_distribution<double> gauss(0.0, 1.0);
  scene.point = origin + RandomUnitVector(rng) * Uniform(rng, 0.0, 0.2);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d direction = RandomUnitVector(rng);
    while (direction.z() < 0.5) {
      direction = RandomUnitVector(rng);
    }
    const Matrix34d p = LookAt(origin + direction * Uniform(rng, 1.0, 3.0), origin, rng);
    scene.cams_from_world.push_back(p);
    scene.observations.push_back(Project(p, scene.point) +
                                 noise * Eigen::Vector2d(gauss(rng), gauss(rng)));
  }
  return scene;
}

TEST(TriangulatePoint, RecoversKnownPointsExactly) {
  std::mt19937 rng(51);
  for (int trial = 0; trial < 3000; ++trial) {
    const TriangulationScene s = RandomScene(rng, 2 + trial % 7, Eigen::Vector3d::Zero());
    const TriangulationResult r = TriangulatePoint(s.cams_from_world, s.observations);
    ASSERT_TRUE(r.ok()) << ToString(r.status);
    EXPECT_THAT(r.point_in_world, testing::EigenNear(s.point, 1e-10));
    EXPECT_LT(r.rms_reprojection_error, 1e-11);
    EXPECT_GT(r.max_ray_angle, 0.0);
    EXPECT_LE(r.max_ray_angle, std::numbers::pi);
  }
}

TEST(TriangulatePoint, ConditionedFarFromTheOrigin) {
  std::mt19937 rng(52);
  const Eigen::Vector3d far(1e4, -2e4, 5e3);  // a rig 20 km from the world origin
  for (int trial = 0; trial < 500; ++trial) {
    const TriangulationScene s = RandomScene(rng, 2 + trial % 4, far);
    const TriangulationResult r = TriangulatePoint(s.cams_from_world, s.observations);
    ASSERT_TRUE(r.ok()) << ToString(r.status);
    EXPECT_THAT(r.point_in_world, testing::EigenNear(s.point, 1e-7));
  }
}

// sigma^2 (J^T J)^-1: the covariance of the maximum-likelihood point (the Cramer-Rao
// bound) for isotropic noise sigma on the normalised coordinates.
Eigen::Matrix3d PointCovariance(const TriangulationScene& s, double sigma) {
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  for (const Matrix34d& p : s.cams_from_world) {
    const Eigen::Vector3d x = p.leftCols<3>() * s.point + p.col(3);
    Eigen::Matrix<double, 2, 3> j;
    j.row(0) = (p.block<1, 3>(0, 0) - x.x() / x.z() * p.block<1, 3>(2, 0)) / x.z();
    j.row(1) = (p.block<1, 3>(1, 0) - x.y() / x.z() * p.block<1, 3>(2, 0)) / x.z();
    information += j.transpose() * j;
  }
  return sigma * sigma * information.inverse();
}

// With noise the (reweighted) DLT point must be as good as the maximum-likelihood one:
// its mean squared error relative to the Cramer-Rao bound is close to 1, and the
// residual matches a 3-parameter fit to 2n numbers, E[rss] = sigma^2 (2n - 3).
TEST(TriangulatePoint, NoisyObservationsNearTheCramerRaoBound) {
  std::mt19937 rng(53);
  constexpr double kSigma = 1e-3;  // normalised units, ~1 px at f = 1000 px
  constexpr int kTrials = 1000, kViews = 4;
  double efficiency = 0, plain_efficiency = 0, reprojection2 = 0, error2 = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const TriangulationScene s = RandomScene(rng, kViews, Eigen::Vector3d::Zero(), kSigma);
    const TriangulationResult r = TriangulatePoint(s.cams_from_world, s.observations);
    ASSERT_TRUE(r.ok()) << ToString(r.status);
    const double e2 = (r.point_in_world - s.point).squaredNorm();
    error2 += e2;
    const double bound = PointCovariance(s, kSigma).trace();
    efficiency += e2 / bound;
    const TriangulationResult plain = TriangulatePoint(s.cams_from_world, s.observations,
                                                       {.reweighting_iterations = 0});
    ASSERT_TRUE(plain.ok());
    plain_efficiency += (plain.point_in_world - s.point).squaredNorm() / bound;
    reprojection2 += r.rms_reprojection_error * r.rms_reprojection_error;
  }
  efficiency /= kTrials;
  plain_efficiency /= kTrials;
  const double residual_ratio = std::sqrt(reprojection2 / kTrials) /
                                (kSigma * std::sqrt((2.0 * kViews - 3) / kViews));
  RecordProperty("rms_point_error_m", std::to_string(std::sqrt(error2 / kTrials)));
  RecordProperty("mse_over_cramer_rao", std::to_string(efficiency));
  RecordProperty("plain_dlt_mse_over_cramer_rao", std::to_string(plain_efficiency));
  RecordProperty("residual_ratio", std::to_string(residual_ratio));
  // An ML estimator gives 1 +- 0.026 (mean of 1000 chi-square(3)/3 terms). The
  // reweighted DLT must be that good; the plain DLT, which minimises an algebraic error
  // weighting views by depth^2, measurably loses (1.29 with this seed).
  EXPECT_NEAR(efficiency, 1.0, 0.1);
  EXPECT_GT(plain_efficiency, efficiency + 0.1);
  EXPECT_NEAR(residual_ratio, 1.0, 0.05);
}

TEST(TriangulatePoint, NormalEquationsRecoverKnownPointsExactly) {
  std::mt19937 rng(63);
  const TriangulationOptions options{.method = LinearTriangulationMethod::kNormalEquations};
  for (int trial = 0; trial < 3000; ++trial) {
    const TriangulationScene s = RandomScene(rng, 2 + trial % 7, Eigen::Vector3d::Zero());
    const TriangulationResult r =
        TriangulatePoint(s.cams_from_world, s.observations, options);
    ASSERT_TRUE(r.ok()) << ToString(r.status);
    EXPECT_THAT(r.point_in_world, testing::EigenNear(s.point, 1e-10));
    EXPECT_LT(r.rms_reprojection_error, 1e-11);
  }
}

// With noise the inhomogeneous method is unbiased but less efficient than the
// reweighted DLT (it weights views by depth, as the plain DLT does).
TEST(TriangulatePoint, NormalEquationsWithNoise) {
  std::mt19937 rng(53);
  constexpr double kSigma = 1e-3;
  constexpr int kTrials = 1000, kViews = 4;
  const TriangulationOptions options{.method = LinearTriangulationMethod::kNormalEquations};
  double efficiency = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const TriangulationScene s = RandomScene(rng, kViews, Eigen::Vector3d::Zero(), kSigma);
    const TriangulationResult r =
        TriangulatePoint(s.cams_from_world, s.observations, options);
    ASSERT_TRUE(r.ok()) << ToString(r.status);
    efficiency +=
        (r.point_in_world - s.point).squaredNorm() / PointCovariance(s, kSigma).trace();
  }
  efficiency /= kTrials;
  RecordProperty("normal_equations_mse_over_cramer_rao", std::to_string(efficiency));
  EXPECT_GT(efficiency, 1.1);  // 1.21 with this seed
  EXPECT_LT(efficiency, 2.0);
}

TEST(TriangulateLinearPoint, GivesTriangulatePointsPointAndStatus) {
  std::mt19937 rng(64);
  for (const LinearTriangulationMethod method :
       {LinearTriangulationMethod::kConditionedDlt,
        LinearTriangulationMethod::kNormalEquations}) {
    for (int trial = 0; trial < 200; ++trial) {
      const TriangulationScene s = RandomScene(rng, 2 + trial % 5, Eigen::Vector3d::Zero(), 1e-3);
      const TriangulationOptions options{.method = method};
      const TriangulationResult full =
          TriangulatePoint(s.cams_from_world, s.observations, options);
      Eigen::Vector3d point = Eigen::Vector3d::Constant(7.0);
      ASSERT_EQ(TriangulateLinearPoint(s.cams_from_world, s.observations, options, &point),
                full.status);
      EXPECT_EQ(point, full.point_in_world);
    }
  }
  // A failure leaves the point untouched: too few views, and behind every camera.
  const TriangulationScene s = RandomScene(rng, 2, Eigen::Vector3d::Zero());
  Eigen::Vector3d point = Eigen::Vector3d::Constant(7.0);
  EXPECT_EQ(TriangulateLinearPoint(std::span(s.cams_from_world).first(1),
                                   std::span(s.observations).first(1), {}, &point),
            TriangulationStatus::kTooFewViews);
  EXPECT_EQ(TriangulateLinearPoint(s.cams_from_world, s.observations,
                                   {.method = LinearTriangulationMethod::kNormalEquations,
                                    .min_depth = 5.0},
                                   &point),
            TriangulationStatus::kBehindCamera);
  EXPECT_EQ(point, Eigen::Vector3d::Constant(7.0));
}

TEST(TriangulatePoint, RigidOverloadMatches) {
  std::mt19937 rng(54);
  const TriangulationScene s = RandomScene(rng, 3, Eigen::Vector3d::Zero());
  std::vector<Rigid3d> rigids;
  for (const Matrix34d& p : s.cams_from_world) {
    rigids.push_back(Rigid3d::FromMatrix(p));
  }
  const TriangulationResult r = TriangulatePoint(rigids, s.observations);
  ASSERT_TRUE(r.ok());
  EXPECT_THAT(r.point_in_world, testing::EigenNear(s.point, 1e-10));
}

void ExpectFailure(const TriangulationResult& r, TriangulationStatus status) {
  EXPECT_EQ(r.status, status) << ToString(r.status) << " instead of " << ToString(status);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.point_in_world, Eigen::Vector3d::Zero());
  EXPECT_TRUE(std::isfinite(r.max_ray_angle));
}

TEST(TriangulatePoint, TooFewViews) {
  std::mt19937 rng(55);
  const TriangulationScene s = RandomScene(rng, 1, Eigen::Vector3d::Zero());
  ExpectFailure(TriangulatePoint(s.cams_from_world, s.observations),
                TriangulationStatus::kTooFewViews);
  ExpectFailure(
      TriangulatePoint(std::span<const Matrix34d>{}, std::span<const Eigen::Vector2d>{}),
      TriangulationStatus::kTooFewViews);
}

TEST(TriangulatePoint, NonFiniteInput) {
  std::mt19937 rng(56);
  TriangulationScene s = RandomScene(rng, 3, Eigen::Vector3d::Zero());
  s.observations[1].x() = std::numeric_limits<double>::quiet_NaN();
  ExpectFailure(TriangulatePoint(s.cams_from_world, s.observations),
                TriangulationStatus::kInvalidInput);
  s = RandomScene(rng, 3, Eigen::Vector3d::Zero());
  s.cams_from_world[2](0, 3) = std::numeric_limits<double>::infinity();
  ExpectFailure(TriangulatePoint(s.cams_from_world, s.observations),
                TriangulationStatus::kInvalidInput);
}

TEST(TriangulatePoint, DegenerateGeometry) {
  std::mt19937 rng(57);
  const Eigen::Vector3d point(0.1, -0.05, 0.02);
  // The same camera twice: no baseline.
  {
    const Matrix34d p = LookAt(Eigen::Vector3d(0, 0, -2), Eigen::Vector3d::Zero(), rng);
    const std::vector<Matrix34d> cams{p, p};
    const std::vector<Eigen::Vector2d> obs{Project(p, point), Project(p, point)};
    ExpectFailure(TriangulatePoint(cams, obs), TriangulationStatus::kDegenerate);
  }
  // Two camera centres on the same ray to the point: every point on it fits.
  {
    const Eigen::Vector3d c1(0, 0, -2);
    const Eigen::Vector3d c2 = c1 + 0.5 * (point - c1);
    const Matrix34d p1 = LookAt(c1, Eigen::Vector3d::Zero(), rng);
    const Matrix34d p2 = LookAt(c2, Eigen::Vector3d(0.3, 0, 0), rng);
    const std::vector<Matrix34d> cams{p1, p2};
    const std::vector<Eigen::Vector2d> obs{Project(p1, point), Project(p2, point)};
    ExpectFailure(TriangulatePoint(cams, obs), TriangulationStatus::kDegenerate);
  }
  // Parallel rays from two centres: the point is at infinity.
  for (int trial = 0; trial < 100; ++trial) {
    const Matrix34d p1 = LookAt(Eigen::Vector3d(0, 0, -2), Eigen::Vector3d::Zero(), rng);
    Matrix34d p2 = p1;
    p2.col(3) += Eigen::Vector3d(Uniform(rng, 0.1, 1), Uniform(rng, -1, 1), 0);
    const Eigen::Vector2d ray(Uniform(rng, -0.5, 0.5), Uniform(rng, -0.5, 0.5));
    const std::vector<Matrix34d> cams{p1, p2};
    const std::vector<Eigen::Vector2d> obs{ray, ray};
    ExpectFailure(TriangulatePoint(cams, obs), TriangulationStatus::kDegenerate);
  }
}

TEST(TriangulatePoint, NormalEquationsDegenerate) {
  std::mt19937 rng(65);
  const Eigen::Vector3d point(0.1, -0.05, 0.02);
  const Matrix34d p = LookAt(Eigen::Vector3d(0, 0, -2), Eigen::Vector3d::Zero(), rng);
  const std::vector<Matrix34d> cams{p, p};
  const std::vector<Eigen::Vector2d> obs{Project(p, point), Project(p, point)};
  ExpectFailure(
      TriangulatePoint(cams, obs, {.method = LinearTriangulationMethod::kNormalEquations}),
      TriangulationStatus::kDegenerate);
}

TEST(TriangulatePoint, BehindCamera) {
  std::mt19937 rng(58);
  for (int trial = 0; trial < 200; ++trial) {
    TriangulationScene s = RandomScene(rng, 3, Eigen::Vector3d::Zero());
    // The point mirrored through the first camera's centre projects to the same
    // normalised coordinates there but lies behind it; in the others it is elsewhere.
    const Eigen::Vector3d c = CameraCenterInWorld(s.cams_from_world[0]);
    const Eigen::Vector3d behind = 2 * c - s.point;
    for (size_t i = 0; i < s.cams_from_world.size(); ++i) {
      s.observations[i] = Project(s.cams_from_world[i], behind);
    }
    ExpectFailure(TriangulatePoint(s.cams_from_world, s.observations),
                  TriangulationStatus::kBehindCamera);
  }
  // min_depth: a point about 1-3 m away is rejected when 5 m is required.
  const TriangulationScene s = RandomScene(rng, 2, Eigen::Vector3d::Zero());
  ExpectFailure(TriangulatePoint(s.cams_from_world, s.observations, {.min_depth = 5.0}),
                TriangulationStatus::kBehindCamera);
}

TEST(TriangulatePoint, SmallRayAngle) {
  std::mt19937 rng(59);
  const Eigen::Vector3d point(0, 0, 0);
  // Cameras 2 m from the point with a 1 cm baseline: angle atan(0.01 / 2) = 0.005 rad.
  const Matrix34d p1 = LookAt(Eigen::Vector3d(0, 0, -2), point, rng);
  const Matrix34d p2 = LookAt(Eigen::Vector3d(0.01, 0, -2), point, rng);
  const std::vector<Matrix34d> cams{p1, p2};
  const std::vector<Eigen::Vector2d> obs{Project(p1, point), Project(p2, point)};
  const TriangulationResult loose = TriangulatePoint(cams, obs);
  ASSERT_TRUE(loose.ok());
  EXPECT_NEAR(loose.max_ray_angle, std::atan2(0.01, 2.0), 1e-12);
  ExpectFailure(TriangulatePoint(cams, obs, {.min_ray_angle = 1.5 * std::numbers::pi / 180}),
                TriangulationStatus::kSmallRayAngle);
}

TEST(TriangulatePoint, MisuseThrows) {
  std::mt19937 rng(60);
  const TriangulationScene s = RandomScene(rng, 3, Eigen::Vector3d::Zero());
  const std::vector<Eigen::Vector2d> two(s.observations.begin(),
                                         s.observations.begin() + 2);
  try {
    TriangulatePoint(s.cams_from_world, two);
    FAIL() << "sizes differ";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInternal);
  }
  EXPECT_THROW(TriangulatePoint(s.cams_from_world, s.observations, {.min_depth = -1}),
               Error);
  EXPECT_THROW(TriangulatePoint(s.cams_from_world, s.observations, {.min_ray_angle = 4}),
               Error);
}

TEST(RayAngle, KnownValues) {
  EXPECT_NEAR(RayAngle(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()), std::numbers::pi / 2,
              1e-15);
  EXPECT_NEAR(RayAngle(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-3, 0, 0)), std::numbers::pi, 1e-15);
  EXPECT_EQ(RayAngle(Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(0, 0, 5)), 0.0);
  EXPECT_EQ(RayAngle(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()), 0.0);
  // Tiny angles to full relative precision (acos would give 0 below ~1e-8).
  EXPECT_NEAR(RayAngle(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1e-12, 0)), 1e-12,
              1e-24);
  EXPECT_NEAR(TriangulationAngle(Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(1, 0, 0),
                                 Eigen::Vector3d(0, 0, 1)),
              std::numbers::pi / 2, 1e-15);
  std::mt19937 rng(61);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d a = RandomUnitVector(rng), b = RandomUnitVector(rng);
    EXPECT_NEAR(RayAngle(a, b), std::acos(std::clamp(a.dot(b), -1.0, 1.0)), 1e-7);
    EXPECT_EQ(RayAngle(a, b), RayAngle(b, a));
    EXPECT_NEAR(RayAngle(2.5 * a, b), RayAngle(a, b), 1e-15);
  }
}

TEST(CameraCenterInWorld, ProjectsToZero) {
  std::mt19937 rng(62);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d c = RandomUnitVector(rng) * Uniform(rng, 0.1, 10);
    const Matrix34d p = LookAt(c, Eigen::Vector3d::Zero(), rng);
    EXPECT_LT((CameraCenterInWorld(p) - c).norm(), 1e-14 * (1 + c.norm()));
  }
}

}  // namespace
}  // namespace hoikit
