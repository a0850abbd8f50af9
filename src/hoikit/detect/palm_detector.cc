#include "hoikit/detect/palm_detector.h"

#include <algorithm>
#include <string>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"

namespace hoikit {

void PalmDetectorOptions::Check() const {
  HOIKIT_CHECK_OPTION(PalmDetectorOptions, min_score,
                      min_score >= 0.0 && min_score <= 1.0);
  HOIKIT_CHECK_OPTION(PalmDetectorOptions, nms_iou, nms_iou > 0.0 && nms_iou < 1.0);
}

cv::dnn::Net LoadOnnx(const std::filesystem::path& onnx) {
  if (!std::filesystem::is_regular_file(onnx)) {
    ThrowBadInput("model file not found", ErrorLocation(onnx.string()),
                  "create the models with `make models` (or scripts/setup.sh)");
  }
  try {
    cv::dnn::Net net = cv::dnn::readNetFromONNX(onnx.string());
    net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
    return net;
  } catch (const cv::Exception& e) {
    ThrowBadInput("OpenCV cannot read the model: " + std::string(e.what()),
                  ErrorLocation(onnx.string()), "re-create it with `make models`");
  }
}

PalmDetector::PalmDetector(const std::filesystem::path& onnx,
                           const PalmDetectorOptions& options)
    : options_(options), net_(LoadOnnx(onnx)), anchors_(PalmAnchors()) {
  options_.Check();
  output_names_ = {"regressors", "scores"};
}

std::vector<PalmDetection> PalmDetector::Detect(const cv::Mat& rgb) {
  const CropRegion letterbox = LetterboxRegion(rgb.size());
  net_.setInput(CropToBlob(rgb, letterbox, kInputSize, cv::BORDER_CONSTANT));
  std::vector<cv::Mat> outs;
  net_.forward(outs, output_names_);
  const cv::Mat& regressors = outs[0];
  const cv::Mat& scores = outs[1];
  if (regressors.total() != anchors_.size() * 18 || scores.total() != anchors_.size()) {
    ThrowBadInput("palm model outputs have unexpected sizes", {},
                  "re-create the models with `make models`");
  }
  std::vector<PalmDetection> palms =
      DecodePalms(regressors.ptr<float>(), scores.ptr<float>(), anchors_, kInputSize,
                  options_.min_score);
  palms = WeightedNms(std::move(palms), options_.nms_iou);
  for (PalmDetection& p : palms) p = PalmToImage(p, letterbox);
  return palms;
}

}  // namespace hoikit
