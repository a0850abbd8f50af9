// One object category in images and video: Objectron's two-stage pipeline (MediaPipe
// objectron_cpu.pbtxt) on OpenCV DNN. The detector finds the object's box among its
// 24 classes; the category's 3D box model then gives the 9 box keypoints in a crop
// around it. While the object is tracked (video), the next frame's crop comes from
// this frame's keypoints and the detector is not run; it runs again on the first
// frame, when the box model's presence drops, and every `search_interval`-th frame.
//
// The keypoints carry no confidence of their own: each gets the crop's presence, the
// model's probability that the crop holds the object.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "hoikit/detect/box_keypoint_model.h"
#include "hoikit/detect/object_detector.h"

namespace hoikit {

struct BoxTrackerOptions {
  BoxCategory category = BoxCategory::kCup;
  std::filesystem::path models_dir;  // empty = DefaultModelsDir()
  ObjectDetectorOptions detector;
  // The box grows by this before the keypoint crop (MediaPipe: 1.5).
  double crop_scale = 1.5;
  // Presence below which the crop holds no object (MediaPipe's threshold: 0.1).
  double min_presence = 0.1;
  bool track = true;  // false: every frame is a new image
  // While tracked, the detector still runs every this many frames (0 = never).
  int search_interval = 0;

  void Check() const;  // crop_scale >= 1, min_presence in [0, 1], search_interval >= 0
};

// The detector classes that stand for a category: cup → Mug, Coffee cup; camera →
// Camera; chair → Chair; sneakers → Footwear.
std::vector<int> DetectorClassesOf(BoxCategory category);

struct BoxTrackerFrame {
  std::vector<ObjectBox> boxes;      // every detector box (empty when it did not run)
  std::optional<BoxKeypoints> object;  // the category's object, when present
  bool ran_detector = false;
  bool tracked = false;  // the crop came from the previous frame's keypoints
};

class BoxTracker {
 public:
  // Loads both models; throws Error(kBadInput) naming a missing one.
  explicit BoxTracker(const BoxTrackerOptions& options);

  // The object in `rgb` (8-bit, 3 channels, RGB order).
  BoxTrackerFrame Process(const cv::Mat& rgb);

  void Reset() { tracked_.reset(); }

 private:
  BoxTrackerOptions options_;
  ObjectDetector detector_;
  BoxKeypointModel keypoints_;
  std::vector<int> classes_;
  std::optional<CropRegion> tracked_;
  long frames_since_search_ = 0;
};

// The crop for the next frame: the keypoints' bounding box grown by `scale`, square.
CropRegion CropFromKeypoints(const BoxKeypoints& keypoints, double scale);

}  // namespace hoikit
