// A MediaPipe-like 2D hand keypoint detector, as a noise model on the projected truth:
//   * noise: isotropic Gaussian per coordinate with σ = hypot(sigma_px, sigma_rel · s),
//     s the palm size in pixels (mean edge of the palm triangle 0-5-17): a floor from
//     the image and a part that scales with the hand because the detector works on a
//     resized crop; fingers get finger_factor × σ;
//   * bias: the keypoints are pulled towards the palm's centroid by bias_rel · (offset)
//     + bias_px (blur erodes the hand's outline at low resolution);
//   * occlusion: an occluder hides the keypoints nearest to a random keypoint; they get
//     low scores and are either guessed far off (gross error) or noisy;
//   * world landmarks: the true 3D keypoints relative to the palm centre, divided by the
//     subject's size (the detector assumes an average hand), plus noise.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/hand/keypoints.h"
#include "hoikit/sim/random.h"

namespace hoikit::sim {

struct DetectorModel {
  double sigma_px = 0.8;     // pixels
  double sigma_rel = 0.004;  // relative to the palm size in pixels
  double finger_factor = 1.5;
  double bias_px = 0.3;        // contraction, pixels
  double bias_rel = 0.005;     // contraction, relative
  double world_sigma = 0.004;  // metres
  double min_score = 0.86;     // scores of visible keypoints, uniform in [min, max]
  double max_score = 0.98;
};

DetectorModel IndoorDetector();
DetectorModel OutdoorDetector();  // harder light: more noise, stronger contraction

struct OcclusionModel {
  int min_keypoints = 2;
  int max_keypoints = 6;
  double gross_fraction = 0.6;  // share of hidden keypoints guessed far off
  double gross_min = 0.15;      // gross error, relative to the palm size in pixels
  double gross_max = 0.5;
};

struct DetectedHand {
  HandDetection detection;
  double noise_px = 0.0;      // σ of the palm keypoints
  std::vector<int> occluded;  // hidden keypoint indices
};

// Detects a hand whose keypoints are `points_in_cam` (metres); `size` is the subject's
// size factor, for the world landmarks. Keypoints that project outside the image are
// clamped to its border with a low score, so no coordinate is ever negative.
DetectedHand DetectHand(
    const Camera& camera,
    const std::array<Eigen::Vector3d, kNumHandKeypoints>& points_in_cam, HandSide side,
    double size, const DetectorModel& model, bool occluded,
    const OcclusionModel& occlusion, Rng& rng);

}  // namespace hoikit::sim
