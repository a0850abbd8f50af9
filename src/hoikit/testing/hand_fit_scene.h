// A small synthetic multi-view hand sequence for the hand fit's tests and benchmark:
// the stand-in model moving smoothly in front of a ring of cameras, its keypoints
// projected with Gaussian pixel noise (and a fraction displaced far, as gross detector
// errors), and "triangulated" keypoints = truth + Gaussian noise. Header-only; the test
// or benchmark links hoikit_handfit and hoikit_testing.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "hoikit/hand/mesh_skinning.h"
#include "hoikit/hand/standin_hand.h"
#include "hoikit/handfit/hand_fit_input.h"
#include "hoikit/testing/ring_rig.h"

namespace hoikit::testing {

struct HandFitScene {
  HandMeshModel model{StandInHandArrays(HandSide::kRight)};
  std::vector<FitCamera> cameras;
  std::vector<HandFitFrame> frames;
  Eigen::VectorXd shape;                   // true betas
  std::vector<HandMeshParameters> truth;   // per frame (45 axis-angles)
  std::vector<PosedHandMesh> true_meshes;  // per frame
  std::vector<int> num_gross;              // per frame: displaced observations
};

struct HandFitSceneOptions {
  int num_cameras = 8;
  int num_frames = 10;
  double noise_px = 1.5;
  double gross_fraction = 0.0;  // 2D observations displaced 40-120 px (kept "valid")
  double noise_3d_m = 0.003;
  unsigned seed = 7;
};

inline HandFitScene MakeHandFitScene(const HandFitSceneOptions& o) {
  HandFitScene scene;
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Rig rig = RingRig(o.num_cameras, 1.0);
  for (const RigCamera& c : rig.cameras) {
    FitCamera f;
    f.rotation = c.cam_from_rig.rotation.toRotationMatrix();
    f.translation = c.cam_from_rig.translation;
    f.fx = c.camera.fx();
    f.fy = c.camera.fy();
    scene.cameras.push_back(f);
  }
  scene.shape = Eigen::VectorXd::Zero(scene.model.num_shape());
  for (int i = 0; i < scene.shape.size(); ++i) scene.shape(i) = 0.6 * normal(rng);
  const HandMeshArrays& a = scene.model.arrays();
  for (int k = 0; k < o.num_frames; ++k) {
    const double t = k / 30.0;
    HandMeshParameters p;
    p.shape = scene.shape;
    // Closing and opening (the first PCA synergy) and a little of the next two.
    p.hand_pose = (0.5 + 0.4 * std::sin(3.0 * t)) * a.pca_components.row(0).transpose() +
                  0.2 * std::sin(2.0 * t + 1.0) * a.pca_components.row(1).transpose() +
                  0.15 * std::cos(2.5 * t) * a.pca_components.row(2).transpose();
    const Eigen::Matrix3d rotation =
        (Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(0.3 * std::sin(2.0 * t), Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(0.2 * t, Eigen::Vector3d::UnitY()))
            .toRotationMatrix();
    const Eigen::AngleAxisd aa(rotation);
    p.global_rotation = aa.angle() * aa.axis();
    p.translation = Eigen::Vector3d(0.05 * std::sin(2.0 * t), 0.04 * t, 0.6 + 0.02 * t);
    const PosedHandMesh mesh = PoseHandMesh(scene.model, HandPoseSpace{}, p);
    HandFitFrame frame;
    frame.t = t;
    int gross = 0;
    for (int c = 0; c < o.num_cameras; ++c) {
      const FitCamera& cam = scene.cameras[c];
      for (int i = 0; i < kNumHandKeypoints; ++i) {
        const Eigen::Vector3d x = cam.rotation * mesh.keypoints[i] + cam.translation;
        FitObservation obs;
        obs.camera = c;
        obs.keypoint = i;
        Eigen::Vector2d pixel(cam.fx * x.x() / x.z(), cam.fy * x.y() / x.z());
        pixel += o.noise_px * Eigen::Vector2d(normal(rng), normal(rng));
        if (unit(rng) < o.gross_fraction) {
          const double angle = 2.0 * M_PI * unit(rng);
          pixel += (40.0 + 80.0 * unit(rng)) *
                   Eigen::Vector2d(std::cos(angle), std::sin(angle));
          ++gross;
        }
        obs.normalised = Eigen::Vector2d(pixel.x() / cam.fx, pixel.y() / cam.fy);
        obs.score = 0.6 + 0.4 * unit(rng);
        frame.observations.push_back(obs);
      }
    }
    for (int i = 0; i < kNumHandKeypoints; ++i) {
      frame.keypoints3d[i] =
          mesh.keypoints[i] +
          o.noise_3d_m * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    }
    scene.frames.push_back(std::move(frame));
    scene.num_gross.push_back(gross);
    scene.truth.push_back(p);
    scene.true_meshes.push_back(mesh);
  }
  return scene;
}

}  // namespace hoikit::testing
