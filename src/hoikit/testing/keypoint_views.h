// Synthetic views of an object's 9 box keypoints for the keypoint-pose tests and
// benchmark: a box at a random distance, direction within the field of view and
// orientation (uniform over SO(3)), its keypoints projected by a RealSense D415-like
// colour camera (1280×720, f = 920 px), with Gaussian pixel noise, random
// confidences, and gross outliers (a keypoint displaced far, with a high confidence:
// the case a confidence threshold cannot catch). Header-only; a test that includes it
// links object_pose.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/object_pose/box_keypoints.h"
#include "hoikit/object_pose/keypoint_pose.h"
#include "hoikit/testing/random.h"

namespace hoikit::testing {

struct KeypointViewOptions {
  Eigen::Vector3d size_m = Eigen::Vector3d(0.10, 0.12, 0.10);  // box extents, metres
  double min_distance_m = 0.35;  // camera to box centre
  double max_distance_m = 0.80;
  double noise_px = 2.0;  // σ per coordinate
  double min_confidence = 0.7;
  double max_confidence = 1.0;
  int outliers = 1;
  double outlier_min_px = 20.0;  // displacement of an outlier, pixels
  double outlier_max_px = 60.0;
  double outlier_confidence = 0.9;
  double margin_px = 5.0;  // every true keypoint at least this far inside the image
};

struct KeypointView {
  Rigid3d cam_from_object;
  std::vector<ObjectKeypoint> keypoints;
  std::vector<int> outliers;  // indices of the displaced keypoints
};

inline Camera KeypointTestCamera() {
  return Camera::Pinhole(CameraModel::kOpenCV, 1280, 720, 920.0, 920.0, 639.5, 359.5);
}

inline KeypointView RandomKeypointView(const Camera& camera,
                                       const KeypointViewOptions& options,
                                       std::mt19937& rng) {
  const std::vector<Eigen::Vector3d> points = BoxKeypointsInObject(options.size_m);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (;;) {
    KeypointView view;
    const double distance = Uniform(rng, options.min_distance_m, options.max_distance_m);
    const Eigen::Vector2d pixel(Uniform(rng, 0.2, 0.8) * camera.width,
                                Uniform(rng, 0.2, 0.8) * camera.height);
    const Eigen::Vector3d ray =
        Eigen::Vector3d((pixel.x() - camera.cx()) / camera.fx(),
                        (pixel.y() - camera.cy()) / camera.fy(), 1.0)
            .normalized();
    view.cam_from_object = Rigid3d(RandomRotation(rng), distance * ray);
    bool inside = true;
    for (const Eigen::Vector3d& p : points) {
      const Eigen::Vector3d x = view.cam_from_object * p;
      inside = inside && x.z() > 0.05 && camera.IsInside(camera.ImgFromCam(x), options.margin_px);
    }
    if (!inside) continue;
    for (const Eigen::Vector3d& p : points) {
      ObjectKeypoint k;
      k.pixel = camera.ImgFromCam(view.cam_from_object * p) +
                options.noise_px * Eigen::Vector2d(normal(rng), normal(rng));
      k.confidence = Uniform(rng, options.min_confidence, options.max_confidence);
      view.keypoints.push_back(k);
    }
    std::vector<int> order(points.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::shuffle(order.begin(), order.end(), rng);
    for (int o = 0; o < options.outliers; ++o) {
      const int i = order[o];
      const double angle = Uniform(rng, 0.0, 2.0 * std::numbers::pi);
      const double length = Uniform(rng, options.outlier_min_px, options.outlier_max_px);
      view.keypoints[i].pixel += length * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      view.keypoints[i].confidence = options.outlier_confidence;
      view.outliers.push_back(i);
    }
    return view;
  }
}

}  // namespace hoikit::testing
