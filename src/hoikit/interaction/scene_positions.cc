#include "hoikit/interaction/scene_positions.h"

#include <vector>

#include "hoikit/core/check.h"
#include "hoikit/core/median.h"

namespace hoikit {

void ScenePositionOptions::Check() const {
  HOIKIT_CHECK_OPTION(ScenePositionOptions, min_keypoint_score,
                      min_keypoint_score >= 0.0 && min_keypoint_score <= 1.0);
  HOIKIT_CHECK_OPTION(ScenePositionOptions, palm_depth_offset_m, palm_depth_offset_m >= 0.0);
  HOIKIT_CHECK_OPTION(ScenePositionOptions, palm_length_m, palm_length_m > 0.0);
  depth.Check();
}

namespace {

// The point at depth z on the ray through `pixel`.
std::optional<Eigen::Vector3d> AtDepth(const Camera& camera, const Eigen::Vector2d& pixel,
                                       double z) {
  if (!(z > 0.0)) return std::nullopt;
  const std::optional<Eigen::Vector2d> ray = camera.CamFromImg(pixel);
  if (!ray) return std::nullopt;
  return Eigen::Vector3d(ray->x() * z, ray->y() * z, z);
}

}  // namespace

std::optional<Eigen::Vector3d> PalmInCam(const Camera& camera, const HandObservation& hand,
                                         const DepthImage* depth,
                                         const ScenePositionOptions& options, bool* from_depth) {
  if (from_depth) *from_depth = false;
  std::vector<double> depths;
  Eigen::Vector2d pixel_sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (const int k : kPalmKeypoints) {
    const Keypoint2D& keypoint = hand.keypoints[k];
    if (keypoint.score < options.min_keypoint_score) continue;
    pixel_sum += keypoint.pixel;
    ++n;
    if (depth != nullptr) {
      if (const std::optional<double> z = DepthAtPixel(*depth, keypoint.pixel, 1)) {
        depths.push_back(*z);
      }
    }
  }
  if (n == 0) return std::nullopt;
  const Eigen::Vector2d pixel = pixel_sum / n;
  if (!depths.empty()) {
    if (from_depth) *from_depth = true;
    return AtDepth(camera, pixel, Median(std::move(depths)) + options.palm_depth_offset_m);
  }
  const Keypoint2D& wrist = hand.keypoints[0];
  const Keypoint2D& middle = hand.keypoints[9];
  if (wrist.score < options.min_keypoint_score || middle.score < options.min_keypoint_score) {
    return std::nullopt;
  }
  const double length_px = (wrist.pixel - middle.pixel).norm();
  if (!(length_px > 1.0)) return std::nullopt;
  return AtDepth(camera, pixel, camera.fx() * options.palm_length_m / length_px);
}

std::optional<Eigen::Vector3d> ObjectCentreInCam(const Camera& camera,
                                                 const ObjectObservation& object,
                                                 const Eigen::Vector3d* size_m,
                                                 const DepthImage* depth,
                                                 const DepthSelection& hand_pixels,
                                                 const ScenePositionOptions& options,
                                                 bool* from_depth) {
  if (from_depth) *from_depth = false;
  const Eigen::Vector2d centre = object.box.Centre();
  const double half_depth = size_m ? 0.25 * (size_m->x() + size_m->z()) : 0.0;
  if (depth != nullptr) {
    const DepthSummary s = DepthOfBox(*depth, object.box, options.depth, hand_pixels, false);
    if (s.ok) {
      if (from_depth) *from_depth = true;
      return AtDepth(camera, centre, s.median_m + half_depth);
    }
  }
  if (size_m == nullptr) return std::nullopt;
  const double side_px = 0.5 * (object.box.Width() + object.box.Height());
  if (!(side_px > 1.0)) return std::nullopt;
  const double extent = 0.5 * (0.5 * (size_m->x() + size_m->z()) + size_m->y());
  return AtDepth(camera, centre, camera.fx() * extent / side_px);
}

}  // namespace hoikit
