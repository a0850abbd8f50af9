// A MediaPipe-like 2D hand keypoint detector, as an error model on the projected truth.
// A two-stage detector of this kind (seed 000 §3, §4.2) finds the palm, cuts a square
// crop around the hand and resamples it to a fixed size (MediaPipe: 224 × 224), and the
// landmark network regresses the keypoints in crop pixels. Hence two scales of error:
//
//   * noise, isotropic Gaussian per coordinate:
//       σ = hypot(sigma_px, sigma_crop_px · crop_side / crop_size) (image pixels),
//     crop_side = crop_scale · s, s the palm size in pixels (mean edge of the palm
//     triangle 0-5-17). The crop-space part is the network's jitter, constant in crop
//     pixels and so proportional to the hand's image size; the floor is the image's own
//     (sensor noise, compression), constant in image pixels. Fingers get
//     finger_factor × σ.
//   * size bias, a contraction of every keypoint towards the palm centroid by
//       bias_px + bias_rel · (its distance from the centroid)   (image pixels).
//     bias_px is the image's blur (optics, motion, demosaicing, noise reduction):
//     blur erodes the hand's silhouette by about its radius in image pixels, and a
//     network trained on sharp crops places the outline keypoints (wrist, index and
//     pinky MCP) inside the eroded outline. It is constant in image pixels, so the
//     relative size bias grows as the hand's image shrinks: the palm triangle loses
//     ~2.5 % at 20 cm, ~12 % at 100 cm indoors. This is the effect ref [21] of seed 000
//     analyses (a constant pixel error gives a range error growing with the square of the
//     range) and what makes fixed-size similar-triangle ranging overestimate more and
//     more with distance (seed 000 Table 2). bias_rel is the part that scales with the
//     hand: the crop's resampling blur and the training labels' convention for joint
//     centres.
//   * occlusion: an occluder hides the keypoints nearest to a random keypoint; they get
//     low scores and are either guessed far off (gross error) or noisy;
//   * world landmarks: the true 3D keypoints relative to the palm centre, divided by the
//     subject's size (the detector assumes an average hand), plus noise.
// docs/ranging.md "The detector model" gives the parameters and the reasoning.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/hand/keypoints.h"
#include "hoikit/core/random.h"

namespace hoikit {

struct DetectorModel {
  double sigma_px = 0.5;       // image-space noise floor, pixels
  double sigma_crop_px = 0.8;  // the landmark network's jitter, crop pixels
  double crop_size = 224.0;    // crop side after resampling, crop pixels
  double crop_scale = 3.0;     // crop side / palm size s (the crop holds the whole hand)
  double finger_factor = 1.5;
  double bias_px = 3.5;        // contraction from the image's blur, image pixels
  double bias_rel = 0.03;      // contraction relative to the offset from the centroid
  double world_sigma = 0.004;  // metres
  double min_score = 0.86;     // scores of visible keypoints, uniform in [min, max]
  double max_score = 0.98;
  // σ of the palm keypoints (image pixels) for a palm of `palm_size_px`.
  double SigmaPx(double palm_size_px) const;
  void Check() const;
};

DetectorModel IndoorDetector();
DetectorModel OutdoorDetector();  // harsh light: more noise, stronger contraction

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
  // The noise each keypoint really got, for the physical limit (ranging_bound.h):
  // σ per coordinate in image pixels (a hidden keypoint guessed nearby: its extra
  // noise included), 0 when its position carries no information (a gross guess, or
  // clamped to the image border); and the σ of its world landmark in the true hand's
  // metres (the detector's σ times the hand's size, since it reports an average hand).
  std::array<double, kNumHandKeypoints> keypoint_noise_px{};
  std::array<double, kNumHandKeypoints> world_noise_m{};
};

// Detects a hand whose keypoints are `points_in_cam` (metres); `size` is the subject's
// size factor, for the world landmarks. Keypoints that project outside the image are
// clamped to its border with a low score, so no coordinate is ever negative.
DetectedHand DetectHand(
    const Camera& camera,
    const std::array<Eigen::Vector3d, kNumHandKeypoints>& points_in_cam, HandSide side,
    double size, const DetectorModel& model, bool occluded,
    const OcclusionModel& occlusion, Rng& rng);

}  // namespace hoikit
