#include "hoikit/handfit/hand_fit.h"

#include <gtest/gtest.h>

#include "hoikit/handfit/angle_limits.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/hand_fit_scene.h"

namespace hoikit {
namespace {

struct Errors {
  double fit_mpjpe = 0.0, input_mpjpe = 0.0, mpvpe = 0.0;
};

Errors Measure(const testing::HandFitScene& scene, const HandFit& fit,
               const HandPoseSpace& space) {
  Errors e;
  int n = 0;
  for (std::size_t f = 0; f < scene.frames.size(); ++f) {
    if (!fit.frames[f]) continue;
    const PosedHandMesh mesh =
        PoseFittedHand(scene.model, space, fit.shape, *fit.frames[f]);
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      e.fit_mpjpe +=
          (fit.frames[f]->keypoints[k] - scene.true_meshes[f].keypoints[k]).norm();
      e.input_mpjpe +=
          (*scene.frames[f].keypoints3d[k] - scene.true_meshes[f].keypoints[k]).norm();
    }
    e.mpvpe += (mesh.vertices - scene.true_meshes[f].vertices).colwise().norm().mean();
    ++n;
  }
  e.fit_mpjpe /= n * kNumHandKeypoints;
  e.input_mpjpe /= n * kNumHandKeypoints;
  e.mpvpe /= n;
  return e;
}

// The fit recovers the true mesh from noisy keypoints: its keypoints are several times
// closer to the truth than the 3D keypoints it was given, and the mesh within a few mm.
TEST(HandFit, RecoversTheTrueMeshFromNoisyViews) {
  testing::HandFitSceneOptions so;
  so.num_frames = 8;
  const testing::HandFitScene scene = testing::MakeHandFitScene(so);
  HandFitOptions options;
  const HandFit fit = FitHandSequence(scene.model, scene.cameras, scene.frames, options);
  EXPECT_EQ(fit.summary.fitted, so.num_frames);
  EXPECT_EQ(fit.summary.skipped, 0);
  const Errors e = Measure(scene, fit, options.space);
  EXPECT_LT(e.fit_mpjpe, 0.5 * e.input_mpjpe) << e.fit_mpjpe << " vs " << e.input_mpjpe;
  EXPECT_LT(e.mpvpe, 0.002);
  // The size direction (beta 0, 6 % per unit) is recovered.
  EXPECT_NEAR(fit.shape(0), scene.shape(0), 0.25);
  for (const auto& frame : fit.frames) {
    ASSERT_TRUE(frame);
    EXPECT_LT(frame->reprojection_px, 3.0 * so.noise_px);
    EXPECT_EQ(frame->num_observations, so.num_cameras * kNumHandKeypoints);
  }
}

// Gross 2D errors (displaced detections still marked valid): with the
// triangulation's mask throughout they are absorbed by the Cauchy loss; remasking
// from the model (the default) drops exactly them and fits as well (8 views of
// displacements of 40-120 px leave the Cauchy loss little to gain; the box's swapped
// hand views are where the mask matters, pipeline/hands_fit_stage_test.cc).
TEST(HandFit, RobustTo2dGrossErrors) {
  testing::HandFitSceneOptions so;
  so.num_frames = 6;
  so.gross_fraction = 0.15;
  const testing::HandFitScene scene = testing::MakeHandFitScene(so);
  HandFitOptions robust;
  robust.remask_sigmas = 0.0;
  const Errors with_cauchy =
      Measure(scene, FitHandSequence(scene.model, scene.cameras, scene.frames, robust),
              robust.space);
  HandFitOptions squared = robust;
  squared.cauchy_2d = 0.0;
  squared.cauchy_3d = 0.0;
  const Errors without =
      Measure(scene, FitHandSequence(scene.model, scene.cameras, scene.frames, squared),
              squared.space);
  EXPECT_LT(with_cauchy.fit_mpjpe, 0.7 * without.fit_mpjpe);
  EXPECT_LT(with_cauchy.mpvpe, 0.003);

  const HandFitOptions remask;
  const HandFit fit = FitHandSequence(scene.model, scene.cameras, scene.frames, remask);
  const Errors remasked = Measure(scene, fit, remask.space);
  EXPECT_LT(remasked.fit_mpjpe, 1.1 * with_cauchy.fit_mpjpe);
  for (std::size_t f = 0; f < scene.frames.size(); ++f) {
    ASSERT_TRUE(fit.frames[f]);
    EXPECT_EQ(fit.frames[f]->num_observations,
              so.num_cameras * kNumHandKeypoints - scene.num_gross[f]);
  }
}

// A hand swap seen by two of four views (as on the box rig): in one frame those views'
// keypoints are the other hand's, 8 cm away, and per keypoint RANSAC picked one pair
// of views: for two keypoints in three the swapped pair (their triangulation is the
// other hand's), for the others the right pair. The warm start and the model's mask
// keep the frame on the true hand; with the triangulation's mask throughout it follows
// the other hand.
TEST(HandFit, AHandSwapInHalfTheViewsDoesNotMoveTheFrame) {
  testing::HandFitSceneOptions so;
  so.num_cameras = 4;
  so.num_frames = 8;
  testing::HandFitScene scene = testing::MakeHandFitScene(so);
  const int swapped = 5;
  const Eigen::Vector3d other_hand(0.08, 0.0, 0.0);
  HandFitFrame& frame = scene.frames[swapped];
  for (FitObservation& o : frame.observations) {
    const bool wrong_pair = o.keypoint % 3 != 0;
    o.valid = (o.camera <= 1) == wrong_pair;
    if (o.camera > 1) continue;
    const FitCamera& c = scene.cameras[o.camera];
    const Eigen::Vector3d x =
        c.rotation * (scene.true_meshes[swapped].keypoints[o.keypoint] + other_hand) +
        c.translation;
    o.normalised = x.head<2>() / x.z();
  }
  for (int k = 0; k < kNumHandKeypoints; ++k)
    if (k % 3 != 0) *frame.keypoints3d[k] += other_hand;
  const auto frame_error = [&](const HandFitOptions& options) {
    const HandFit fit =
        FitHandSequence(scene.model, scene.cameras, scene.frames, options);
    double error = 0.0;
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      error +=
          (fit.frames[swapped]->keypoints[k] - scene.true_meshes[swapped].keypoints[k])
              .norm();
    }
    return error / kNumHandKeypoints;
  };
  EXPECT_LT(frame_error(HandFitOptions{}), 0.003);
  HandFitOptions seed_mask;
  seed_mask.remask_sigmas = 0.0;
  EXPECT_GT(frame_error(seed_mask), 0.02);
}

// PCA pose space (12 components) fits too, and frames without enough triangulated
// keypoints are skipped and counted, never fitted.
TEST(HandFit, PcaSpaceAndSkippedFrames) {
  testing::HandFitSceneOptions so;
  so.num_frames = 6;
  testing::HandFitScene scene = testing::MakeHandFitScene(so);
  for (int k = 3; k < kNumHandKeypoints; ++k) scene.frames[2].keypoints3d[k].reset();
  HandFitOptions options;
  options.space.pca_components = 12;
  const HandFit fit = FitHandSequence(scene.model, scene.cameras, scene.frames, options);
  EXPECT_EQ(fit.summary.skipped, 1);
  EXPECT_FALSE(fit.frames[2]);
  EXPECT_EQ(fit.frames[0]->hand_pose.size(), 12);
  // The truth uses three synergies only, so twelve components can reproduce it.
  EXPECT_LT(Measure(scene, fit, options.space).mpvpe, 0.002);
}

TEST(HandFit, AngleLimitsHoldTheMeanAndStopHyperextension) {
  const HandMeshModel model(StandInHandArrays(HandSide::kRight));
  const AngleLimits limits = DefaultAngleLimits(model);
  const Eigen::VectorXd& mean = model.arrays().pca_mean;
  for (int j = 0; j < kMeshJoints - 1; ++j) {
    EXPECT_EQ(AngleLimitExcess(limits[j], mean.segment<3>(3 * j)), 0.0) << j;
  }
  // The index PIP (MANO joint 2) bent 1 rad backwards: 0.85 rad past its bound.
  const Eigen::Vector3d back = -1.0 * limits[1].axes.row(0).transpose();
  EXPECT_NEAR(AngleLimitExcess(limits[1], back), 0.85, 1e-9);
}

TEST(HandFit, BadModelAndOptions) {
  HandMeshArrays arrays = StandInHandArrays(HandSide::kRight);
  arrays.shape_dirs = arrays.shape_dirs.leftCols(5).eval();
  const HandMeshModel five(arrays);
  const std::string message =
      testing::ErrorMessage([&] { FitHandSequence(five, {}, {}, HandFitOptions{}); });
  EXPECT_NE(message.find("5 shape directions"), std::string::npos) << message;
  HandFitOptions bad;
  bad.sigma_2d_px = 0.0;
  EXPECT_NE(
      testing::ErrorMessage([&] { bad.Check(); }, ErrorKind::kUsage).find("sigma_2d_px"),
      std::string::npos);
}

}  // namespace
}  // namespace hoikit
