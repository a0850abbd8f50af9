#include "hoikit/sim/handover_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "hoikit/object_pose/box_keypoints.h"

namespace hoikit {

DetectorModel HandoverHandDetector() {
  DetectorModel model;
  model.sigma_px = 0.6;
  model.sigma_crop_px = 0.8;
  model.bias_px = 0.8;
  model.bias_rel = 0.02;
  return model;
}

namespace {

// Whether the point is hidden behind the surface seen at its pixel.
bool Hidden(const Camera& camera, const HandoverRender& render, const Eigen::Vector3d& x,
            double tolerance) {
  if (x.z() <= 0.0) return true;
  const Eigen::Vector2d p = camera.ImgFromCam(x);
  const int u = static_cast<int>(std::lround(p.x())), v = static_cast<int>(std::lround(p.y()));
  if (u < 0 || v < 0 || u >= camera.width || v >= camera.height) return true;
  const float seen = render.z_m[v * camera.width + u];
  return seen > 0.0f && seen < x.z() - tolerance;
}

PixelBox Jitter(const PixelBox& box, double fraction, Rng& rng) {
  const double w = box.Width(), h = box.Height();
  PixelBox out{box.x0 + fraction * w * rng.Normal(), box.y0 + fraction * h * rng.Normal(),
               box.x1 + fraction * w * rng.Normal(), box.y1 + fraction * h * rng.Normal()};
  if (out.x1 < out.x0) std::swap(out.x0, out.x1);
  if (out.y1 < out.y0) std::swap(out.y0, out.y1);
  return out;
}

PixelBox Clip(const PixelBox& box, const Camera& camera) {
  return {std::clamp(box.x0, -0.5, camera.width - 0.5), std::clamp(box.y0, -0.5, camera.height - 0.5),
          std::clamp(box.x1, -0.5, camera.width - 0.5), std::clamp(box.y1, -0.5, camera.height - 0.5)};
}

}  // namespace

PixelBox TrueObjectBox(const Camera& camera, const Rigid3d& cam_from_object,
                       const Eigen::Vector3d& size_m) {
  const double inf = std::numeric_limits<double>::infinity();
  PixelBox box{inf, inf, -inf, -inf};
  for (const Eigen::Vector3d& k : BoxKeypointsInObject(size_m)) {
    const Eigen::Vector3d x = cam_from_object * k;
    if (x.z() <= 0.01) return {};
    const Eigen::Vector2d p = camera.ImgFromCam(x);
    box = {std::min(box.x0, p.x()), std::min(box.y0, p.y()), std::max(box.x1, p.x()),
           std::max(box.y1, p.y())};
  }
  return Clip(box, camera);
}

SimulatedDetections DetectHandover(const HandoverScene& scene,
                                   const std::vector<Rigid3d>& objects_in_cam,
                                   const std::array<Eigen::Vector3d, kNumHandKeypoints>& hand,
                                   bool hand_visible, const HandoverRender& render,
                                   const HandoverDetectorOptions& options, Rng& rng) {
  const Camera& camera = scene.camera;
  SimulatedDetections out;
  if (hand_visible && rng.Uniform() >= options.hand_miss_probability) {
    const DetectedHand detected =
        DetectHand(camera, hand, HandSide::kRight, 1.0, options.hand, false, OcclusionModel{}, rng);
    HandObservation h;
    h.side = HandSide::kRight;
    h.score = detected.detection.score;
    h.keypoints = detected.detection.keypoints;
    const double inf = std::numeric_limits<double>::infinity();
    PixelBox bounds{inf, inf, -inf, -inf};
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      Keypoint2D& kp = h.keypoints[k];
      if (Hidden(camera, render, hand[k], options.hidden_depth_m)) {
        kp.score = std::min(kp.score, rng.Uniform(0.1, 0.45));
        kp.pixel += 2.0 * detected.noise_px * Eigen::Vector2d(rng.Normal(), rng.Normal());
        kp.pixel = kp.pixel.cwiseMax(Eigen::Vector2d(0.0, 0.0))
                       .cwiseMin(Eigen::Vector2d(camera.width - 1.0, camera.height - 1.0));
      }
      bounds = {std::min(bounds.x0, kp.pixel.x()), std::min(bounds.y0, kp.pixel.y()),
                std::max(bounds.x1, kp.pixel.x()), std::max(bounds.y1, kp.pixel.y())};
    }
    h.box = Clip(Jitter(bounds.Expanded(options.hand_box_pad), options.box_noise, rng), camera);
    out.hands.push_back(h);
  }
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const HandoverSceneObject& object = scene.objects[o];
    const PixelBox truth = TrueObjectBox(camera, objects_in_cam[o], object.size_m);
    const int footprint = render.footprint_pixels[o];
    if (footprint <= 0 || !truth.IsValid() || truth.Area() < 4.0) continue;
    const double seen = static_cast<double>(render.visible_pixels[o]) / footprint;
    if (seen < options.min_visible_fraction) continue;
    if (rng.Uniform() < options.object_miss_probability + 0.2 * (1.0 - seen)) continue;
    ObjectObservation detection;
    detection.class_name = object.class_name;
    detection.score = std::clamp(rng.Uniform(0.6, 0.95) * std::pow(seen, 0.3), 0.0, 1.0);
    detection.box = Clip(Jitter(truth, options.box_noise, rng), camera);
    std::vector<ObjectKeypoint> keypoints;
    const double sigma = options.keypoint_noise * truth.Diagonal();
    for (const Eigen::Vector3d& k : BoxKeypointsInObject(object.size_m)) {
      const Eigen::Vector3d x = objects_in_cam[o] * k;
      const bool hidden = Hidden(camera, render, x, options.hidden_depth_m);
      const double s = hidden ? 2.0 * sigma : sigma;
      keypoints.push_back({camera.ImgFromCam(x) + s * Eigen::Vector2d(rng.Normal(), rng.Normal()),
                           hidden ? rng.Uniform(0.35, 0.7) : rng.Uniform(0.7, 1.0)});
    }
    if (rng.Uniform() < options.outlier_probability) {
      ObjectKeypoint& k = keypoints[rng.Below(kNumBoxKeypoints)];
      const double angle = rng.Uniform(0.0, 2.0 * std::numbers::pi);
      k.pixel += rng.Uniform(0.2, 0.5) * truth.Diagonal() *
                 Eigen::Vector2d(std::cos(angle), std::sin(angle));
      k.confidence = rng.Uniform(0.6, 0.9);
    }
    out.objects.push_back(detection);
    out.object_keypoints.push_back(std::move(keypoints));
    out.object_ids.push_back(static_cast<int>(o));
  }
  return out;
}

}  // namespace hoikit
