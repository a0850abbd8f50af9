#include "hoikit/detect/box_tracker.h"

#include <algorithm>

#include "hoikit/core/check.h"
#include "hoikit/detect/object_model_files.h"

namespace hoikit {

void BoxTrackerOptions::Check() const {
  detector.Check();
  HOIKIT_CHECK_OPTION(BoxTrackerOptions, crop_scale, crop_scale >= 1.0);
  HOIKIT_CHECK_OPTION(BoxTrackerOptions, min_presence,
                      min_presence >= 0.0 && min_presence <= 1.0);
  HOIKIT_CHECK_OPTION(BoxTrackerOptions, search_interval, search_interval >= 0);
}

std::vector<int> DetectorClassesOf(BoxCategory category) {
  const auto id = [](std::string_view name) { return *OidV4ClassId(name); };
  switch (category) {
    case BoxCategory::kCup: return {id("Mug"), id("Coffee cup")};
    case BoxCategory::kCamera: return {id("Camera")};
    case BoxCategory::kChair: return {id("Chair")};
    case BoxCategory::kSneakers: return {id("Footwear")};
  }
  return {};
}

CropRegion CropFromKeypoints(const BoxKeypoints& keypoints, double scale) {
  Eigen::Vector2d lo = keypoints.image[0], hi = keypoints.image[0];
  for (const Eigen::Vector2d& p : keypoints.image) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  ObjectBox box;
  box.center = 0.5 * (lo + hi);
  box.size = hi - lo;
  return BoxKeypointCrop(box, scale);
}

namespace {

ObjectModelFiles CheckedFiles(const BoxTrackerOptions& options) {
  options.Check();
  return FindObjectModels(options.models_dir, options.category);
}

}  // namespace

BoxTracker::BoxTracker(const BoxTrackerOptions& options)
    : options_(options),
      detector_(CheckedFiles(options).detector, options.detector),
      keypoints_(FindObjectModels(options.models_dir, options.category).keypoints),
      classes_(DetectorClassesOf(options.category)) {}

BoxTrackerFrame BoxTracker::Process(const cv::Mat& rgb) {
  BoxTrackerFrame frame;
  const bool search = !tracked_ || !options_.track ||
                      (options_.search_interval > 0 &&
                       ++frames_since_search_ >= options_.search_interval);
  std::optional<CropRegion> crop = options_.track ? tracked_ : std::nullopt;
  frame.tracked = crop.has_value();
  if (search) {
    frames_since_search_ = 0;
    frame.ran_detector = true;
    frame.boxes = detector_.Detect(rgb);
    const auto it = std::find_if(frame.boxes.begin(), frame.boxes.end(), [&](const ObjectBox& b) {
      return std::count(classes_.begin(), classes_.end(), b.class_id) > 0;
    });
    if (it != frame.boxes.end()) {
      crop = BoxKeypointCrop(*it, options_.crop_scale);
      frame.tracked = false;
    }
  }
  tracked_.reset();
  if (!crop) return frame;
  BoxKeypoints found = keypoints_.Run(rgb, *crop);
  if (found.presence < options_.min_presence) return frame;
  tracked_ = CropFromKeypoints(found, options_.crop_scale);
  frame.object = found;
  return frame;
}

}  // namespace hoikit
