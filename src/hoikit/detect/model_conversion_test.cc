// The converted ONNX models, run by OpenCV DNN, against the independent numpy
// evaluation of the original TFLite graphs (tools/models/tflite_reference.py) on the
// same inputs: a seeded image and a real hand photograph. Hand and Objectron models
// alike; a model that is not there is skipped.
#include <gtest/gtest.h>

#include <cstdint>
#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "hoikit/detect/model_files.h"
#include "hoikit/detect/palm_detector.h"
#include "hoikit/detect/object_decode.h"
#include "hoikit/testing/object_models.h"

namespace hoikit {
namespace {

// Reads make_reference.py's file: "HKRF", count, then (name, rank, dims, float32 data).
std::vector<std::pair<std::string, cv::Mat>> ReadReference(
    const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4];
  std::uint32_t count = 0;
  in.read(magic, 4);
  in.read(reinterpret_cast<char*>(&count), 4);
  EXPECT_TRUE(in && std::memcmp(magic, "HKRF", 4) == 0) << path;
  std::vector<std::pair<std::string, cv::Mat>> arrays;
  for (std::uint32_t i = 0; in && i < count; ++i) {
    std::uint32_t len = 0, rank = 0;
    in.read(reinterpret_cast<char*>(&len), 4);
    std::string name(len, '\0');
    in.read(name.data(), len);
    in.read(reinterpret_cast<char*>(&rank), 4);
    std::vector<std::uint32_t> dims(rank);
    in.read(reinterpret_cast<char*>(dims.data()), 4 * rank);
    std::vector<int> sizes(dims.begin(), dims.end());
    cv::Mat m(static_cast<int>(rank), sizes.data(), CV_32F);
    in.read(reinterpret_cast<char*>(m.data), static_cast<std::streamsize>(m.total() * 4));
    arrays.emplace_back(name, m);
  }
  EXPECT_TRUE(in) << "truncated " << path;
  return arrays;
}

struct Case {
  const char* model;
  const char* input;
  // Largest allowed |onnx - reference| per output name.
  std::map<std::string, double> tolerance;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.model << " on the " << c.input << " input";
}

class ModelConversion : public ::testing::TestWithParam<Case> {};

// The reference arrays of `c` and OpenCV's outputs of the ONNX model on the same input
// (in the reference's order, input first, then the outputs).
struct Evaluated {
  std::vector<std::pair<std::string, cv::Mat>> ref;
  std::vector<cv::Mat> outs;
};

Evaluated Evaluate(const Case& c) {
  const auto dir = DefaultModelsDir();
  Evaluated e;
  e.ref = ReadReference(dir / (std::string(c.model) + ".reference_" + c.input + ".bin"));
  EXPECT_GE(e.ref.size(), 3u);
  if (e.ref.size() < 3) return e;
  EXPECT_EQ(e.ref[0].first, "input");
  cv::dnn::Net net = LoadOnnx(dir / (std::string(c.model) + ".onnx"));
  net.setInput(e.ref[0].second);
  std::vector<cv::String> names;
  for (std::size_t i = 1; i < e.ref.size(); ++i) names.push_back(e.ref[i].first);
  net.forward(e.outs, names);
  return e;
}

TEST_P(ModelConversion, OnnxAgreesWithTheTfliteReference) {
  const Case& c = GetParam();
  if (!testing::ModelPresent(c.model)) GTEST_SKIP() << testing::MissingModelMessage(c.model);
  const auto [ref, outs] = Evaluate(c);
  ASSERT_GE(ref.size(), 3u);
  for (std::size_t i = 1; i < ref.size(); ++i) {
    const cv::Mat got = outs[i - 1].reshape(1, 1);
    const cv::Mat want = ref[i].second.reshape(1, 1);
    ASSERT_EQ(got.total(), want.total()) << ref[i].first;
    const double diff = cv::norm(got, want, cv::NORM_INF);
    ASSERT_TRUE(c.tolerance.count(ref[i].first)) << ref[i].first;
    EXPECT_LE(diff, c.tolerance.at(ref[i].first))
        << c.model << " " << c.input << " " << ref[i].first;
    RecordProperty(std::string(c.input) + "_" + ref[i].first + "_max_abs_diff",
                   std::to_string(diff));
  }
}

// Landmarks are in 224-pixel crop units: 1e-3 pixel is the bound. Regressors
// are in 192-pixel detector units; scores are logits; world landmarks are metres.
const std::map<std::string, double> kLandmarkTol = {{"landmarks", 1e-3},
                                                    {"presence", 1e-5},
                                                    {"handedness", 1e-5},
                                                    {"world_landmarks", 1e-5}};
const std::map<std::string, double> kPalmTol = {{"regressors", 1e-3}, {"scores", 1e-3}};
// Objectron: box encodings are SSD offsets (a box's pixels are checked below), class
// scores logits; keypoints are in 224-pixel crop units, presence a probability.
const std::map<std::string, double> kSsdTol = {{"box_encodings", 1e-3},
                                               {"class_logits", 1e-3}};
const std::map<std::string, double> kBoxTol = {{"keypoints", 1e-3}, {"presence", 1e-5}};

INSTANTIATE_TEST_SUITE_P(
    AllModels, ModelConversion,
    ::testing::Values(Case{"hand_landmark_full", "random", kLandmarkTol},
                      Case{"hand_landmark_full", "photo", kLandmarkTol},
                      Case{"hand_landmark_lite", "random", kLandmarkTol},
                      Case{"hand_landmark_lite", "photo", kLandmarkTol},
                      Case{"palm_detection_full", "random", kPalmTol},
                      Case{"palm_detection_full", "photo", kPalmTol},
                      Case{"palm_detection_lite", "random", kPalmTol},
                      Case{"palm_detection_lite", "photo", kPalmTol},
                      Case{"object_detection_oidv4", "random", kSsdTol},
                      Case{"object_detection_oidv4", "photo", kSsdTol},
                      Case{"object_detection_3d_cup", "random", kBoxTol},
                      Case{"object_detection_3d_cup", "photo", kBoxTol},
                      Case{"object_detection_3d_camera", "random", kBoxTol},
                      Case{"object_detection_3d_camera", "photo", kBoxTol},
                      Case{"object_detection_3d_chair", "random", kBoxTol},
                      Case{"object_detection_3d_chair", "photo", kBoxTol},
                      Case{"object_detection_3d_sneakers", "random", kBoxTol},
                      Case{"object_detection_3d_sneakers", "photo", kBoxTol}),
    [](const auto& info) {
      return std::string(info.param.model) + "_" + info.param.input;
    });

// The detector's boxes decoded from both sets of outputs, every anchor's, agree to
// 1e-3 pixels of its 300x300 input.
TEST(ObjectDetectorConversion, DecodedBoxesAgreeToAThousandthOfAPixel) {
  const Case c{"object_detection_oidv4", "photo", kSsdTol};
  if (!testing::ModelPresent(c.model)) GTEST_SKIP() << testing::MissingModelMessage(c.model);
  const auto [ref, outs] = Evaluate(c);
  ASSERT_EQ(ref.size(), 3u);
  const std::vector<SsdAnchor> anchors = OidV4Anchors();
  const auto decode = [&](const cv::Mat& boxes, const cv::Mat& logits) {
    return DecodeObjectBoxes(boxes.ptr<float>(), logits.ptr<float>(), anchors, 24, 0.0);
  };
  const auto want = decode(ref[1].second, ref[2].second);
  const auto got = decode(outs[0], outs[1]);
  ASSERT_EQ(want.size(), anchors.size());
  ASSERT_EQ(got.size(), anchors.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    worst = std::max({worst, 300.0 * (got[i].center - want[i].center).cwiseAbs().maxCoeff(),
                      300.0 * (got[i].size - want[i].size).cwiseAbs().maxCoeff()});
  }
  EXPECT_LE(worst, 1e-3);
  RecordProperty("max_box_diff_px", std::to_string(worst));
}

}  // namespace
}  // namespace hoikit
