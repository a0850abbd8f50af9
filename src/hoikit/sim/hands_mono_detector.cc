#include "hoikit/sim/hands_mono_detector.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "hoikit/core/check.h"

namespace hoikit {

double DetectorModel::SigmaPx(double palm_size_px) const {
  return std::hypot(sigma_px, sigma_crop_px * crop_scale * palm_size_px / crop_size);
}

void DetectorModel::Check() const {
  HOIKIT_CHECK_OPTION(DetectorModel, sigma_px, sigma_px >= 0);
  HOIKIT_CHECK_OPTION(DetectorModel, sigma_crop_px, sigma_crop_px >= 0);
  HOIKIT_CHECK_OPTION(DetectorModel, crop_size, crop_size > 0);
  HOIKIT_CHECK_OPTION(DetectorModel, crop_scale, crop_scale > 0);
  HOIKIT_CHECK_OPTION(DetectorModel, finger_factor, finger_factor >= 0);
  HOIKIT_CHECK_OPTION(DetectorModel, bias_px, bias_px >= 0);
  HOIKIT_CHECK_OPTION(DetectorModel, bias_rel, bias_rel >= 0 && bias_rel < 0.5);
  HOIKIT_CHECK_OPTION(DetectorModel, world_sigma, world_sigma >= 0);
  HOIKIT_CHECK_OPTION(DetectorModel, min_score,
                      min_score >= 0 && min_score <= max_score && max_score <= 1);
}

// Indoors: the DetectorModel defaults (dim light: a slower shutter and the phone's
// noise reduction blur the image by ~2-3 px).
DetectorModel IndoorDetector() { return DetectorModel{}; }

// Outdoors: harsh light and hard shadows lower the hand's contrast against a cluttered
// background; more jitter, a noisier floor, stronger erosion, lower scores.
DetectorModel OutdoorDetector() {
  DetectorModel m;
  m.sigma_px = 1.0;
  m.sigma_crop_px = 1.4;
  m.bias_px = 4.5;
  m.bias_rel = 0.04;
  m.world_sigma = 0.007;
  m.min_score = 0.75;
  m.max_score = 0.95;
  return m;
}

DetectedHand DetectHand(
    const Camera& camera,
    const std::array<Eigen::Vector3d, kNumHandKeypoints>& points_in_cam, HandSide side,
    double size, const DetectorModel& model, bool occluded,
    const OcclusionModel& occlusion, Rng& rng) {
  DetectedHand out;
  HandDetection& det = out.detection;
  det.side = side;
  std::array<Eigen::Vector2d, kNumHandKeypoints> px;
  for (int i = 0; i < kNumHandKeypoints; ++i) px[i] = camera.ImgFromCam(points_in_cam[i]);
  const double s =
      ((px[kIndexMcp] - px[kPinkyMcp]).norm() + (px[kWrist] - px[kPinkyMcp]).norm() +
       (px[kWrist] - px[kIndexMcp]).norm()) /
      3.0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (int i : kPalmKeypoints) centroid += px[i] / 5.0;
  const double sigma = model.SigmaPx(s);
  out.noise_px = sigma;

  std::vector<bool> hidden(kNumHandKeypoints, false);
  if (occluded) {
    const int centre = static_cast<int>(rng.Uniform() * kNumHandKeypoints);
    const int k = occlusion.min_keypoints +
                  static_cast<int>(rng.Uniform() * (occlusion.max_keypoints -
                                                    occlusion.min_keypoints + 1));
    std::array<int, kNumHandKeypoints> order;
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return (px[a] - px[centre]).squaredNorm() < (px[b] - px[centre]).squaredNorm();
    });
    for (int j = 0; j < k; ++j) hidden[order[j]] = true;
  }
  for (int i = 0; i < kNumHandKeypoints; ++i) {
    Keypoint2D& kp = det.keypoints[i];
    const Eigen::Vector2d offset = px[i] - centroid;
    const double r = offset.norm();
    Eigen::Vector2d p = px[i];
    // Never past the centroid (a curled fingertip can lie close to it).
    if (r > 1e-9) p -= std::min(model.bias_rel * r + model.bias_px, 0.5 * r) * offset / r;
    const double si = i == kWrist || i % 4 == 1 ? sigma : sigma * model.finger_factor;
    const double nx = rng.Normal(), ny = rng.Normal();
    p += si * Eigen::Vector2d(nx, ny);
    kp.score = rng.Uniform(model.min_score, model.max_score);
    out.keypoint_noise_px[i] = si;
    if (hidden[i]) {
      out.occluded.push_back(i);
      kp.score = rng.Uniform(0.05, 0.45);
      if (rng.Uniform() < occlusion.gross_fraction) {
        const double angle = rng.Uniform(0.0, 2.0 * M_PI);
        const double e = rng.Uniform(occlusion.gross_min, occlusion.gross_max) * s;
        p += e * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        out.keypoint_noise_px[i] = 0.0;
      } else {
        const double gx = rng.Normal(), gy = rng.Normal();
        p += 2.0 * si * Eigen::Vector2d(gx, gy);
        out.keypoint_noise_px[i] = std::sqrt(5.0) * si;  // hypot(si, 2 si)
      }
    }
    const Eigen::Vector2d lo(0.0, 0.0), hi(camera.width - 1.0, camera.height - 1.0);
    const Eigen::Vector2d clamped = p.cwiseMax(lo).cwiseMin(hi);
    if (clamped != p) {
      kp.score = std::min(kp.score, 0.1);
      out.keypoint_noise_px[i] = 0.0;
    }
    kp.pixel = clamped;
  }
  det.score = occluded ? rng.Uniform(0.6, 0.85) : rng.Uniform(0.9, 0.99);

  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int i : kPalmKeypoints) c += points_in_cam[i] / 5.0;
  std::array<Eigen::Vector3d, kNumHandKeypoints> world;
  for (int i = 0; i < kNumHandKeypoints; ++i) {
    const double ws = hidden[i] ? 3.0 * model.world_sigma : model.world_sigma;
    out.world_noise_m[i] = ws * size;
    const double wx = rng.Normal(), wy = rng.Normal(), wz = rng.Normal();
    world[i] = (points_in_cam[i] - c) / size + ws * Eigen::Vector3d(wx, wy, wz);
  }
  det.world = world;
  return out;
}

}  // namespace hoikit
