#include "hoikit/calib/surveyed_pnp.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "hoikit/camera/camera_rigs.h"
#include "hoikit/core/angles.h"
#include "hoikit/core/error.h"
#include "hoikit/testing/random.h"

namespace hoikit {
namespace {


// 12 surveyed points (seed 003 B.1's count) spread in the middle of the box.
std::vector<SurveyedPoint> TwelvePoints(std::mt19937& rng, double spread = 0.15,
                                        const Eigen::Vector3d& centre = {0, 0, 0}) {
  std::vector<SurveyedPoint> points;
  for (int i = 0; i < 12; ++i) {
    points.push_back({100 + i, centre + testing::RandomPoints(rng, 1, spread).col(0)});
  }
  return points;
}

std::vector<PointAnnotation> Annotate(const RigCamera& cam,
                                      const std::vector<SurveyedPoint>& points,
                                      double noise_px, std::mt19937& rng) {
  std::normal_distribution<double> gauss(0.0, noise_px);
  std::vector<PointAnnotation> out;
  for (const SurveyedPoint& p : points) {
    const Eigen::Vector2d px = cam.camera.ImgFromCam(cam.cam_from_rig * p.in_world);
    out.push_back({p.id, px + Eigen::Vector2d(gauss(rng), gauss(rng))});
  }
  return out;
}

struct PoseErrors {
  double worst_rotation = 0.0;     // radians
  double worst_translation = 0.0;  // metres, of the camera centre
};

PoseErrors LocateRig(const Rig& rig, double spread, const Eigen::Vector3d& centre,
                     double noise_px, int trials, std::mt19937& rng) {
  PoseErrors errors;
  for (int trial = 0; trial < trials; ++trial) {
    const std::vector<SurveyedPoint> points = TwelvePoints(rng, spread, centre);
    for (const RigCamera& cam : rig.cameras) {
      const SurveyedPose pose = LocateFromSurveyedPoints(
          cam.camera, points, Annotate(cam, points, noise_px, rng));
      EXPECT_TRUE(pose.ok) << cam.name << ": " << pose.failure;
      if (!pose.ok) continue;
      EXPECT_EQ(pose.inliers, 12) << cam.name;
      EXPECT_TRUE(pose.outlier_ids.empty());
      EXPECT_LT(pose.rms_px, 3.0 * noise_px + 1e-4);
      errors.worst_rotation =
          std::max(errors.worst_rotation,
                   RotationDistance(pose.cam_from_world, cam.cam_from_rig));
      errors.worst_translation = std::max(
          errors.worst_translation, (pose.cam_from_world.Inverse().translation -
                                     cam.cam_from_rig.Inverse().translation)
                                        .norm());
    }
  }
  return errors;
}

TEST(SurveyedPnpTest, NoiselessPointsGiveTheExactPoses) {
  std::mt19937 rng(17);
  const PoseErrors box = LocateRig(BoxRig(), 0.15, {0, 0, 0}, 0.0, 2, rng);
  EXPECT_LT(box.worst_rotation, 1e-6);
  EXPECT_LT(box.worst_translation, 1e-6);
}

TEST(SurveyedPnpTest, TwelvePointsWithOnePixelNoise) {
  // TACO's setting (seed 003 B.1): 12 cameras of 1800 px focal length 1.1 m around a
  // table, 12 points over 0.6 m of it, 3 draws (36 poses). 1 px is 0.55 mrad at 1.1 m:
  // the worst pose is ~0.3 deg off and its centre ~6 mm, mostly along the viewing
  // direction (depth against focal length); the same figures as the maximum-likelihood
  // refinement's spread, so the data's limit.
  std::mt19937 rng(19);
  const PoseErrors ring = LocateRig(RingRig(), 0.3, {0, 0, 0.15}, 1.0, 3, rng);
  EXPECT_LT(ring.worst_rotation, 0.4 * kRadiansPerDegree);
  EXPECT_LT(ring.worst_translation, 0.01);
  // Seed 004's box (520 px wide lenses, points within 0.3 m at 0.25 m): 1 px is ~2 mrad
  // per point, and the worst of 20 poses is a few tenths of a degree and ~2 mm (the
  // refinement is the maximum-likelihood pose on the pixels, so this is the data's
  // limit, not the solver's).
  const PoseErrors box = LocateRig(BoxRig(), 0.15, {0, 0, 0}, 1.0, 5, rng);
  EXPECT_LT(box.worst_rotation, 0.6 * kRadiansPerDegree);
  EXPECT_LT(box.worst_translation, 0.003);
}

TEST(SurveyedPnpTest, AMislabelledPointIsNamed) {
  const Rig rig = BoxRig();
  std::mt19937 rng(23);
  const std::vector<SurveyedPoint> points = TwelvePoints(rng);
  const RigCamera& cam = rig.cameras[0];
  std::vector<PointAnnotation> annotations = Annotate(cam, points, 0.5, rng);
  std::swap(annotations[3].id, annotations[7].id);  // two labels exchanged
  annotations[10].id = 999;                         // an id nobody surveyed
  const SurveyedPose pose = LocateFromSurveyedPoints(cam.camera, points, annotations);
  ASSERT_TRUE(pose.ok) << pose.failure;
  EXPECT_EQ(pose.outlier_ids, (std::vector<int>{103, 107}));
  EXPECT_EQ(pose.unknown_ids, std::vector<int>{999});
  EXPECT_EQ(pose.inliers, 9);
  EXPECT_LT(RotationDistance(pose.cam_from_world, cam.cam_from_rig), 0.2 * kRadiansPerDegree);
}

TEST(SurveyedPnpTest, TooFewPointsFailTheCameraAndDuplicatesAreErrors) {
  const Rig rig = BoxRig();
  std::mt19937 rng(29);
  std::vector<SurveyedPoint> points = TwelvePoints(rng);
  const RigCamera& cam = rig.cameras[1];
  std::vector<PointAnnotation> annotations = Annotate(cam, points, 0.5, rng);
  annotations.resize(5);
  const SurveyedPose few = LocateFromSurveyedPoints(cam.camera, points, annotations);
  EXPECT_FALSE(few.ok);
  EXPECT_NE(few.failure.find("5 annotated points"), std::string::npos) << few.failure;
  EXPECT_FALSE(LocateFromSurveyedPoints(cam.camera, points, {}).ok);
  annotations.push_back(annotations[0]);
  EXPECT_THROW(LocateFromSurveyedPoints(cam.camera, points, annotations), Error);
  points.push_back(points[2]);
  EXPECT_THROW(LocateFromSurveyedPoints(cam.camera, points, {}), Error);
}

}  // namespace
}  // namespace hoikit
