// hoikit's palm PnP: exact on exact data, robust to a gross outlier, the same optimum
// as Ceres on the same objective, and near the Cramér-Rao bound on noisy data.
#include "hoikit/ranging/palm_pose.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <gtest/gtest.h>

#include <random>

#include "hoikit/ranging/palm_pnp_ranging.h"
#include "hoikit/ranging/ranging_bound.h"
#include "hoikit/testing/cameras.h"

namespace hoikit {
namespace {


struct PalmScene {
  std::array<Eigen::Vector3d, 5> layout;
  Rigid3d cam_from_palm;
  HandDetection det;
};

PalmScene MakeScene(std::mt19937& rng, double distance, double tilt, HandSide side,
                double noise_px = 0.0) {
  PalmScene s;
  s.layout = AveragePalmLayout(side);
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d axis(u(rng), u(rng), 0.0);
  const Eigen::Matrix3d facing = Eigen::Vector3d(1, -1, -1).asDiagonal();
  const Eigen::Matrix3d r =
      facing * Eigen::AngleAxisd(tilt, axis.normalized()).toRotationMatrix();
  const Eigen::Vector3d dir(0.2 * u(rng), 0.15 * u(rng), 1.0);
  s.cam_from_palm = Rigid3d(r, distance * dir.normalized());
  std::normal_distribution<double> n(0.0, noise_px);
  s.det.side = side;
  s.det.score = 0.95;
  for (int j = 0; j < 5; ++j) {
    const Eigen::Vector2d px = testing::RangingPinhole().ImgFromCam(s.cam_from_palm * s.layout[j]);
    const double nx = n(rng), ny = n(rng);
    s.det.keypoints[kPalmKeypoints[j]] = {px + Eigen::Vector2d(nx, ny), 0.9};
  }
  return s;
}

TEST(PalmPose, ExactOnExactDataForAnyTiltAndSide) {
  std::mt19937 rng(3);
  for (int i = 0; i < 200; ++i) {
    const double tilt = 1.22 * (i % 20) / 19.0;  // up to 70°
    const HandSide side = i % 2 ? HandSide::kLeft : HandSide::kRight;
    const PalmScene s = MakeScene(rng, 0.2 + 0.8 * (i % 7) / 6.0, tilt, side);
    const PalmPose p = SolvePalmPose(ObservePalm(s.det, testing::RangingPinhole()), s.layout);
    ASSERT_EQ(p.status, RangeStatus::kOk);
    EXPECT_NEAR(p.distance, s.cam_from_palm.translation.norm(), 1e-7) << i;
  }
}

TEST(PalmPose, RejectsAGrossOutlierAndNeedsThreeKeypoints) {
  std::mt19937 rng(4);
  for (int i = 0; i < 50; ++i) {
    PalmScene s = MakeScene(rng, 0.5, 0.4, HandSide::kRight, 0.5);
    // An MCP far off. (A displaced wrist cannot be told from a tilt about the nearly
    // collinear MCPs by the palm alone: there the detector's score has to say it.)
    s.det.keypoints[kPalmKeypoints[1 + i % 4]].pixel += Eigen::Vector2d(25.0, -18.0);
    PalmPoseOptions loo;
    loo.leave_one_out = true;  // the absorbed-outlier case needs the subsets
    const PalmPose p = SolvePalmPose(ObservePalm(s.det, testing::RangingPinhole()), s.layout, loo);
    ASSERT_EQ(p.status, RangeStatus::kOk);
    EXPECT_NEAR(p.distance / 0.5, 1.0, 0.03) << i;
  }
  {
    // The same displaced wrist with a low score is down-weighted and harmless.
    PalmScene w = MakeScene(rng, 0.5, 0.4, HandSide::kRight, 0.5);
    w.det.keypoints[kWrist].pixel += Eigen::Vector2d(25.0, -18.0);
    w.det.keypoints[kWrist].score = 0.3;
    const PalmPose p = SolvePalmPose(ObservePalm(w.det, testing::RangingPinhole()), w.layout);
    EXPECT_NEAR(p.distance / 0.5, 1.0, 0.02);
  }
  PalmScene s = MakeScene(rng, 0.5, 0.4, HandSide::kRight);
  s.det.keypoints[kIndexMcp].score = 0.1;
  s.det.keypoints[kRingMcp].score = 0.0;
  s.det.keypoints[kWrist].pixel.x() = NAN;
  const PalmPose p = SolvePalmPose(ObservePalm(s.det, testing::RangingPinhole()), s.layout);
  EXPECT_EQ(p.status, RangeStatus::kTooFewKeypoints);
  EXPECT_EQ(p.used, 2);
}

// The same Cauchy objective in Ceres (angle-axis + translation, autodiff).
struct ReprojectionCost {
  Eigen::Vector3d x;
  Eigen::Vector2d m;
  template <typename T>
  bool operator()(const T* aa, const T* t, T* r) const {
    const T p[3] = {T(x.x()), T(x.y()), T(x.z())};
    T y[3];
    ceres::AngleAxisRotatePoint(aa, p, y);
    for (int k = 0; k < 3; ++k) y[k] += t[k];
    r[0] = 800.0 * (y[0] / y[2] - m.x());
    r[1] = 800.0 * (y[1] / y[2] - m.y());
    return true;
  }
};

TEST(PalmPose, SameOptimumAsCeres) {
  std::mt19937 rng(5);
  for (int i = 0; i < 20; ++i) {
    const PalmScene s = MakeScene(rng, 0.6, 0.5, HandSide::kRight, 1.5);
    const PalmObservation obs = ObservePalm(s.det, testing::RangingPinhole());
    PalmPoseOptions options;
    options.robust_scale_rel = 0.0;  // a fixed Cauchy scale, as in the Ceres problem
    options.max_iterations = 50;     // to convergence (the default stops at ~1e-5)
    const PalmPose p = SolvePalmPose(obs, s.layout, options);
    ASSERT_EQ(p.status, RangeStatus::kOk);
    const double scale = options.robust_scale_px;
    const Eigen::AngleAxisd aa(p.cam_from_palm.rotation);
    const Eigen::Vector3d aa_vec = aa.angle() * aa.axis();
    double angle_axis[3] = {aa_vec.x(), aa_vec.y(), aa_vec.z()};
    double t[3] = {p.cam_from_palm.translation.x(), p.cam_from_palm.translation.y(),
                   p.cam_from_palm.translation.z()};
    ceres::Problem problem;
    for (int j = 0; j < 5; ++j) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<ReprojectionCost, 2, 3, 3>(
              new ReprojectionCost{s.layout[j], obs.normalised[kPalmKeypoints[j]]}),
          new ceres::CauchyLoss(scale), angle_axis, t);
    }
    ceres::Solver::Options so;
    so.function_tolerance = 1e-15;
    so.gradient_tolerance = 1e-15;
    so.parameter_tolerance = 1e-15;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    // IRLS converges linearly: the same optimum to 20 ppm (20 µm at 1 m).
    EXPECT_NEAR(std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]), p.distance,
                2e-5 * p.distance);
  }
}

// The truth and the applied noise of a scene, for the bound: the palm centre is the
// layout's origin.
PalmBoundFrame BoundFrame(const PalmScene& s, double sigma) {
  PalmBoundFrame f;
  for (int j = 0; j < 5; ++j) {
    f.palm_in_cam[j] = s.cam_from_palm * s.layout[j];
    f.noise_px[j] = sigma;
  }
  return f;
}

TEST(PalmPose, NearTheCramerRaoBound) {
  std::mt19937 rng(6);
  const double sigma = 1.0;
  double sum2 = 0.0, crb2 = 0.0;
  const int n = 3000;
  for (int i = 0; i < n; ++i) {
    const PalmScene s = MakeScene(rng, 0.6, 0.3, HandSide::kRight, sigma);
    const PalmPose p = SolvePalmPose(ObservePalm(s.det, testing::RangingPinhole()), s.layout);
    const double d = s.cam_from_palm.translation.norm();
    sum2 += std::pow(p.distance - d, 2);
    crb2 += std::pow(*DistanceCrbStd(BoundFrame(s, sigma), testing::RangingPinhole()), 2);
  }
  const double ratio = std::sqrt(sum2 / crb2);
  EXPECT_GT(ratio, 0.9);  // nobody beats the bound (up to Monte Carlo noise)
  EXPECT_LT(ratio, 1.15);
  // The bound scales with the noise; a world-landmark orientation only lowers it.
  const PalmScene s = MakeScene(rng, 0.6, 0.3, HandSide::kRight);
  PalmBoundFrame f1 = BoundFrame(s, 1.0);
  EXPECT_NEAR(s.cam_from_palm.translation.norm(), f1.Centre().norm(), 1e-12);
  EXPECT_NEAR(*DistanceCrbStd(BoundFrame(s, 2.0), testing::RangingPinhole()),
              2.0 * *DistanceCrbStd(f1, testing::RangingPinhole()), 1e-9);
  PalmBoundFrame with_world = f1;
  with_world.world_noise_m.fill(0.004);
  EXPECT_LT(*DistanceCrbStd(with_world, testing::RangingPinhole()), *DistanceCrbStd(f1, testing::RangingPinhole()));
  // Two informative keypoints: no bound from the image alone, one with the world
  // landmarks' orientation (4 image coordinates for the 3 translation parameters).
  f1.noise_px = {1.0, 1.0, 0.0, 0.0, 0.0};
  EXPECT_FALSE(DistanceCrbStd(f1, testing::RangingPinhole()).has_value());
  with_world.noise_px = f1.noise_px;
  EXPECT_TRUE(DistanceCrbStd(with_world, testing::RangingPinhole()).has_value());
  EXPECT_FALSE(DistanceCrbStd(with_world, testing::RangingPinhole(), {.with_world_landmarks = false}));
}

}  // namespace
}  // namespace hoikit
