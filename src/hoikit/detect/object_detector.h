// Objectron's object detector (SSD MobileNetV2 trained on Open Images V4, 24 classes)
// run through OpenCV DNN: the whole image stretched to 300x300 in [-1, 1] (MediaPipe's
// STRETCH mode and zero-centred tensor), anchors decoded, per-class NMS, back to image
// pixels (object_decode.h).
#pragma once

#include <array>
#include <filesystem>
#include <opencv2/dnn.hpp>
#include <optional>
#include <string_view>
#include <vector>

#include "hoikit/detect/object_decode.h"

namespace hoikit {

// The detector's label map (object_detection_oidv4_labelmap.txt of the package), by
// class index; 0 is the background.
inline constexpr int kNumOidV4Classes = 24;
const std::array<std::string_view, kNumOidV4Classes>& OidV4ClassNames();

// The class index of `name` ("Mug", "Coffee cup", ...), if the detector knows it.
std::optional<int> OidV4ClassId(std::string_view name);

struct ObjectDetectorOptions {
  // Minimum class probability (MediaPipe's objectron graph: 0.6 in decoding, then 0.4
  // in its filter; hoikit keeps one threshold).
  double min_score = 0.5;
  // Boxes of one class overlapping by more IoU than this are one object (MediaPipe: 0.4).
  double nms_iou = 0.4;
  // At most this many boxes per image, best first (MediaPipe keeps 1 per frame).
  int max_boxes = 10;

  void Check() const;  // min_score in [0, 1], nms_iou in (0, 1), max_boxes >= 1
};

class ObjectDetector {
 public:
  static constexpr int kInputSize = 300;

  // Loads the ONNX model; throws Error(kBadInput) naming a missing or unreadable file.
  ObjectDetector(const std::filesystem::path& onnx, const ObjectDetectorOptions& options);

  // Objects in `rgb` (8-bit, 3 channels, RGB order), boxes in image pixels, best first.
  std::vector<ObjectBox> Detect(const cv::Mat& rgb);

  // The network alone on `rgb`, without decoding (for the speed benchmark).
  void Infer(const cv::Mat& rgb);

 private:
  ObjectDetectorOptions options_;
  cv::dnn::Net net_;
  std::vector<SsdAnchor> anchors_;
  std::vector<cv::String> output_names_;
  std::vector<cv::Mat> outputs_;
};

}  // namespace hoikit
