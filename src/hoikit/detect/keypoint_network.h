// A user's own ONNX keypoint network run through OpenCV DNN: any model that takes an
// image crop and outputs K 2D keypoints with (optionally) confidences, described by a
// small spec (its file format: io/handover/keypoint_network_spec_json.h) - e.g. seed
// 002's HOMR object decoder, 27 numbers = 9 x (x, y, confidence) for the box
// keypoints of object_pose/box_keypoints.h, or a hand network's 21 keypoints.
//
// Input: the crop (crop_region.h) resized to width x height, channels in `channel_order`,
// each value (v - mean[c]) / std[c] with v the 8-bit value (0..255), NCHW float32.
// Output `output` (the first output when empty): K x 3 values (x, y, confidence) or
// K x 2 (x, y; confidence 1) in row-major order, x, y in `coordinates`: normalised
// crop coordinates in [0, 1], or input pixels of the width x height tensor.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <opencv2/dnn.hpp>
#include <string>
#include <vector>

#include "hoikit/detect/crop_region.h"

namespace hoikit {

struct KeypointNetworkSpec {
  int width = 224;   // input tensor, pixels
  int height = 224;
  bool bgr = false;  // channel order of the input: false RGB, true BGR
  std::array<double, 3> mean = {0.0, 0.0, 0.0};       // per input channel, 0..255 units
  std::array<double, 3> std = {255.0, 255.0, 255.0};  // per input channel (> 0)
  std::string output;       // output name; empty = the network's first output
  int keypoints = 9;        // K
  bool confidences = true;  // K x 3 (x, y, confidence) or K x 2
  bool normalised = true;   // x, y in [0, 1] of the crop, or input pixels

  // Throws hoikit::Error (kUsage) naming the field.
  void Check() const;
  int OutputSize() const { return keypoints * (confidences ? 3 : 2); }
};

struct NetworkKeypoint {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // image pixels, OpenCV convention
  double confidence = 1.0;
};

class KeypointNetwork {
 public:
  // Loads the model and runs it once on a blank input to check that the spec matches
  // it: an output name it does not have, or an output of another size than the spec's
  // K x 3 (or K x 2), is Error(kBadInput) naming the model file and the spec's field.
  KeypointNetwork(const std::filesystem::path& onnx, const KeypointNetworkSpec& spec);

  // The keypoints of `region` of `rgb` (8-bit, 3 channels, RGB order), in image pixels.
  std::vector<NetworkKeypoint> Run(const cv::Mat& rgb, const CropRegion& region);

  const KeypointNetworkSpec& spec() const { return spec_; }

 private:
  cv::Mat Forward(const cv::Mat& blob);

  std::filesystem::path onnx_;
  KeypointNetworkSpec spec_;
  cv::dnn::Net net_;
};

// Maps the raw output (spec.OutputSize() values) of a crop `region` to image pixels.
std::vector<NetworkKeypoint> KeypointsFromOutput(const float* output,
                                                 const KeypointNetworkSpec& spec,
                                                 const CropRegion& region);

}  // namespace hoikit
