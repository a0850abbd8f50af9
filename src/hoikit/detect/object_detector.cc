#include "hoikit/detect/object_detector.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/detect/palm_detector.h"

namespace hoikit {
namespace {

// The whole image as the detector's input region (stretched, not letterboxed).
CropRegion WholeImage(cv::Size size) {
  CropRegion r;
  r.center = {0.5 * size.width - 0.5, 0.5 * size.height - 0.5};
  r.width = size.width;
  r.height = size.height;
  return r;
}

}  // namespace

const std::array<std::string_view, kNumOidV4Classes>& OidV4ClassNames() {
  static const std::array<std::string_view, kNumOidV4Classes> names = {
      "???",     "Bicycle",    "Boot",           "Laptop",           "Person",
      "Chair",   "Cattle",     "Desk",           "Cat",              "Computer mouse",
      "Computer monitor",      "Box",            "Mug",              "Coffee cup",
      "Stationary bicycle",    "Table",          "Bottle",           "High heels",
      "Vehicle", "Footwear",   "Dog",            "Book",             "Camera",
      "Car"};
  return names;
}

std::optional<int> OidV4ClassId(std::string_view name) {
  const auto& names = OidV4ClassNames();
  const auto it = std::find(names.begin() + 1, names.end(), name);
  if (it == names.end()) return std::nullopt;
  return static_cast<int>(it - names.begin());
}

void ObjectDetectorOptions::Check() const {
  HOIKIT_CHECK_OPTION(ObjectDetectorOptions, min_score,
                      min_score >= 0.0 && min_score <= 1.0);
  HOIKIT_CHECK_OPTION(ObjectDetectorOptions, nms_iou, nms_iou > 0.0 && nms_iou < 1.0);
  HOIKIT_CHECK_OPTION(ObjectDetectorOptions, max_boxes, max_boxes >= 1);
}

ObjectDetector::ObjectDetector(const std::filesystem::path& onnx,
                               const ObjectDetectorOptions& options)
    : options_(options), net_(LoadOnnx(onnx)), anchors_(OidV4Anchors()) {
  options_.Check();
  output_names_ = {"box_encodings", "class_logits"};
}

void ObjectDetector::Infer(const cv::Mat& rgb) {
  // Area averaging (no aliasing on large images), then (v - 127.5) / 127.5 in [-1, 1].
  cv::Mat small;
  cv::resize(rgb, small, cv::Size(kInputSize, kInputSize), 0.0, 0.0, cv::INTER_AREA);
  net_.setInput(cv::dnn::blobFromImage(small, 1.0 / 127.5, cv::Size(),
                                       cv::Scalar::all(127.5)));
  net_.forward(outputs_, output_names_);
}

std::vector<ObjectBox> ObjectDetector::Detect(const cv::Mat& rgb) {
  Infer(rgb);
  const cv::Mat& boxes = outputs_[0];
  const cv::Mat& logits = outputs_[1];
  if (boxes.total() != anchors_.size() * 4 ||
      logits.total() != anchors_.size() * kNumOidV4Classes) {
    ThrowBadInput("object detector outputs have unexpected sizes", {},
                  "re-create the models with `make models`");
  }
  std::vector<ObjectBox> found = DecodeObjectBoxes(
      boxes.ptr<float>(), logits.ptr<float>(), anchors_, kNumOidV4Classes, options_.min_score);
  found = SuppressObjectBoxes(std::move(found), options_.nms_iou, options_.max_boxes);
  const CropRegion whole = WholeImage(rgb.size());
  for (ObjectBox& b : found) b = ObjectBoxToImage(b, whole);
  return found;
}

}  // namespace hoikit
