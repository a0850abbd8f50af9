// MediaPipe's hand landmark model run through OpenCV DNN on one rotated hand crop:
// 21 landmarks mapped back to image pixels, hand presence, handedness, and world
// landmarks turned back from the crop's axes into the camera's.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <opencv2/dnn.hpp>
#include <vector>

#include "hoikit/detect/crop_region.h"
#include "hoikit/hand/skeleton.h"

namespace hoikit {

struct HandLandmarks {
  CropRegion region;  // the crop the model saw
  // x, y: image pixels (OpenCV convention); z: depth relative to the wrist, in the
  // same pixel scale (MediaPipe's z times the crop width), smaller = nearer.
  std::array<Eigen::Vector3d, kNumHandKeypoints> image{};
  // Metres, origin near the hand's centre, axes parallel to the camera's (x right,
  // y down, z forward), as MediaPipe's world landmarks.
  std::array<Eigen::Vector3d, kNumHandKeypoints> world{};
  double presence = 0.0;  // probability that the crop holds a hand
  // The model's handedness output: probability of "Left" for an image taken as a
  // mirrored (selfie) view, MediaPipe's convention; see hand_tracker.h.
  double left_if_mirrored = 0.0;
};

class LandmarkModel {
 public:
  static constexpr int kInputSize = 224;

  // Loads the ONNX model; throws Error(kBadInput) naming a missing or unreadable file.
  explicit LandmarkModel(const std::filesystem::path& onnx);

  // Runs the model on `region` of `rgb` (8-bit, 3 channels, RGB order).
  HandLandmarks Run(const cv::Mat& rgb, const CropRegion& region);

 private:
  cv::dnn::Net net_;
  std::vector<cv::String> output_names_;
};

// Maps raw model outputs to the image: `landmarks` and `world` are the 63 values each
// (x, y, z per point) of the model for a crop `region`.
HandLandmarks LandmarksFromOutputs(const float* landmarks, const float* world,
                                   double presence, double handedness,
                                   const CropRegion& region);

}  // namespace hoikit
