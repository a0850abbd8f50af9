// Objectron's 3D box models (cup, camera, chair, sneakers; MediaPipe
// box_landmark_cpu.pbtxt) run through OpenCV DNN on one object crop: the 9 projected
// keypoints of the object's 3D bounding box (centre + 8 corners, in the order of
// object_pose/box_keypoints.h) mapped back to image pixels, and the box presence.
//
// The models in @mediapipe/objectron@0.4.1675468480 regress the 18 coordinates
// directly (a fully connected head, input pixels of the 224x224 crop), not the
// heatmap + displacement fields of the 1-stage Objectron: decoding is the map from
// crop to image. They give one presence for the whole box and no per-keypoint
// confidence.
//
// The crop: the detector's box grown by `crop_scale` (MediaPipe: 1.5), made square on
// its longer side (MediaPipe letterboxes the grown box instead; the square crop fills
// those bands with image content rather than black, the keypoints map back the same),
// the image's edge pixels repeated outside it, RGB in [0, 1].
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <opencv2/dnn.hpp>
#include <string_view>
#include <vector>

#include "hoikit/detect/crop_region.h"
#include "hoikit/detect/object_decode.h"

namespace hoikit {

inline constexpr int kNumBoxModelKeypoints = 9;

struct BoxKeypoints {
  CropRegion region;  // the crop the model saw
  std::array<Eigen::Vector2d, kNumBoxModelKeypoints> image{};  // pixels, OpenCV convention
  double presence = 0.0;  // probability that the crop holds the object (MediaPipe: > 0.1)
};

// The four categories of the package's 3D models, by ONNX file stem.
enum class BoxCategory { kCup, kCamera, kChair, kSneakers };
std::string_view BoxCategoryName(BoxCategory category);  // "cup", "camera", ...

// The square crop for `box` (image pixels) grown by `scale`.
CropRegion BoxKeypointCrop(const ObjectBox& box, double scale = 1.5);

// Maps the model's 18 outputs (x, y per keypoint, crop input pixels) to the image.
BoxKeypoints BoxKeypointsFromOutputs(const float* keypoints, double presence,
                                     const CropRegion& region);

class BoxKeypointModel {
 public:
  static constexpr int kInputSize = 224;

  // Loads the ONNX model; throws Error(kBadInput) naming a missing or unreadable file.
  explicit BoxKeypointModel(const std::filesystem::path& onnx);

  // Runs the model on `region` of `rgb` (8-bit, 3 channels, RGB order).
  BoxKeypoints Run(const cv::Mat& rgb, const CropRegion& region);

  // The network alone on `region`, without decoding (for the speed benchmark).
  void Infer(const cv::Mat& rgb, const CropRegion& region);

 private:
  cv::dnn::Net net_;
  std::vector<cv::String> output_names_;
  std::vector<cv::Mat> outputs_;
};

}  // namespace hoikit
