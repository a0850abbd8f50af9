#include "hoikit/detect/keypoint_network.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/detect/palm_detector.h"

namespace hoikit {

void KeypointNetworkSpec::Check() const {
  HOIKIT_CHECK_OPTION(KeypointNetworkSpec, width, width >= 1 && width <= 4096);
  HOIKIT_CHECK_OPTION(KeypointNetworkSpec, height, height >= 1 && height <= 4096);
  const double smallest_std = std::min({std[0], std[1], std[2]});
  HOIKIT_CHECK_OPTION(KeypointNetworkSpec, smallest_std, smallest_std > 0.0);
  HOIKIT_CHECK_OPTION(KeypointNetworkSpec, keypoints, keypoints >= 1 && keypoints <= 1000);
}

std::vector<NetworkKeypoint> KeypointsFromOutput(const float* output,
                                                 const KeypointNetworkSpec& spec,
                                                 const CropRegion& region) {
  const int stride = spec.confidences ? 3 : 2;
  const Eigen::Vector2d to_normalised =
      spec.normalised ? Eigen::Vector2d(1.0, 1.0)
                      : Eigen::Vector2d(1.0 / spec.width, 1.0 / spec.height);
  std::vector<NetworkKeypoint> keypoints(spec.keypoints);
  for (int k = 0; k < spec.keypoints; ++k) {
    const float* v = output + stride * k;
    keypoints[k].pixel =
        ImageFromCrop(region, Eigen::Vector2d(v[0], v[1]).cwiseProduct(to_normalised));
    keypoints[k].confidence = spec.confidences ? v[2] : 1.0;
  }
  return keypoints;
}

KeypointNetwork::KeypointNetwork(const std::filesystem::path& onnx,
                                 const KeypointNetworkSpec& spec)
    : onnx_(onnx), spec_(spec), net_(LoadOnnx(onnx)) {
  spec_.Check();
  const int sizes[4] = {1, 3, spec_.height, spec_.width};
  const cv::Mat out = Forward(cv::Mat(4, sizes, CV_32F, cv::Scalar(0.0f)));
  if (static_cast<int>(out.total()) != spec_.OutputSize()) {
    ThrowBadInput("the model-spec does not match the ONNX outputs: output '" +
                      (spec_.output.empty() ? std::string("(first)") : spec_.output) +
                      "' has " + std::to_string(out.total()) + " values, the spec's " +
                      std::to_string(spec_.keypoints) + " keypoints x " +
                      (spec_.confidences ? "3" : "2") + " need " +
                      std::to_string(spec_.OutputSize()),
                  ErrorLocation(onnx.string(), 0, "output.keypoints"),
                  "fix the spec's output.keypoints / output.confidences");
  }
}

cv::Mat KeypointNetwork::Forward(const cv::Mat& blob) {
  try {
    net_.setInput(blob);
    return spec_.output.empty() ? net_.forward() : net_.forward(spec_.output);
  } catch (const cv::Exception& e) {
    ThrowBadInput("the model-spec does not match the ONNX model: " + std::string(e.what()),
                  ErrorLocation(onnx_.string(), 0, spec_.output.empty() ? "input" : "output.name"),
                  "check the spec's input size and output name against the model");
  }
}

std::vector<NetworkKeypoint> KeypointNetwork::Run(const cv::Mat& rgb, const CropRegion& region) {
  const cv::Mat out = Forward(NormalisedCropBlob(
      rgb, region, cv::Size(spec_.width, spec_.height), spec_.bgr, spec_.mean, spec_.std));
  return KeypointsFromOutput(out.ptr<float>(), spec_, region);
}

}  // namespace hoikit
