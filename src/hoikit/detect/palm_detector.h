// MediaPipe's palm detector run through OpenCV DNN: the whole image letterboxed to
// 192x192, anchors decoded, weighted NMS, back to image pixels.
#pragma once

#include <filesystem>
#include <opencv2/dnn.hpp>
#include <vector>

#include "hoikit/detect/palm_decode.h"

namespace hoikit {

struct PalmDetectorOptions {
  // Minimum palm probability (MediaPipe min_score_thresh / min_detection_confidence).
  double min_score = 0.5;
  // Weighted-NMS IoU above which two boxes are one palm (MediaPipe: 0.3).
  double nms_iou = 0.3;

  void Check() const;  // min_score in [0, 1], nms_iou in (0, 1)
};

class PalmDetector {
 public:
  static constexpr int kInputSize = 192;

  // Loads the ONNX model; throws Error(kBadInput) naming the file if it is missing or
  // OpenCV cannot read it.
  PalmDetector(const std::filesystem::path& onnx, const PalmDetectorOptions& options);

  // Palms in `rgb` (8-bit, 3 channels, RGB order), in image pixels, best first.
  std::vector<PalmDetection> Detect(const cv::Mat& rgb);

 private:
  PalmDetectorOptions options_;
  cv::dnn::Net net_;
  std::vector<Anchor> anchors_;
  std::vector<cv::String> output_names_;
};

// Reads an ONNX model with OpenCV DNN (CPU backend), turning OpenCV's exceptions into
// Error(kBadInput) naming the file.
cv::dnn::Net LoadOnnx(const std::filesystem::path& onnx);

}  // namespace hoikit
