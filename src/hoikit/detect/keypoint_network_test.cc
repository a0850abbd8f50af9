// The runner for a user's keypoint network on a tiny ONNX graph this test writes itself
// (testing/tiny_onnx.h): Flatten then Gemm, 27 outputs = 9 x (x, y,
// confidence) whose values are known, one of them depending on the normalised input.
#include "hoikit/detect/keypoint_network.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/testing/temp_dir.h"
#include "hoikit/testing/tiny_onnx.h"

namespace hoikit {
namespace {

constexpr int kSide = 8;
constexpr int kOut = 27;

// The known outputs: keypoint k at (0.1 + 0.1 k, 0.9 - 0.1 k), confidence 0.5 + 0.05 k,
// plus, on keypoint 0's confidence, the mean of the first input channel.
float Bias(int i) {
  const int k = i / 3, c = i % 3;
  return c == 0 ? 0.1f + 0.1f * k : c == 1 ? 0.9f - 0.1f * k : 0.5f + 0.05f * k;
}

std::filesystem::path WriteTinyModel(const std::filesystem::path& dir) {
  const int in = 3 * kSide * kSide;
  std::vector<float> w(kOut * in, 0.0f), b(kOut);
  for (int j = 0; j < kSide * kSide; ++j) w[2 * in + j] = 1.0f / (kSide * kSide);
  for (int i = 0; i < kOut; ++i) b[i] = Bias(i);
  return testing::WriteAffineOnnx(dir / "tiny.onnx", 3, kSide, kSide,
                                  {{"keypoints", b, w}});
}

class KeypointNetworkTest : public ::testing::Test {
 protected:
  KeypointNetworkSpec Spec() const {
    KeypointNetworkSpec spec;
    spec.width = spec.height = kSide;
    spec.mean = {100.0, 0.0, 0.0};
    spec.std = {50.0, 1.0, 1.0};
    spec.output = "keypoints";
    return spec;
  }
  testing::TempDir dir_;
  std::filesystem::path model_ = WriteTinyModel(dir_.path());
  // R 200, G 50, B 10 everywhere.
  cv::Mat image_ = cv::Mat(60, 100, CV_8UC3, cv::Scalar(200, 50, 10));
  CropRegion region_{{50.0, 40.0}, 80.0, 80.0, 0.0};
};

TEST_F(KeypointNetworkTest, KeypointsMapFromTheCropToTheImage) {
  KeypointNetwork network(model_, Spec());
  const std::vector<NetworkKeypoint> k = network.Run(image_, region_);
  ASSERT_EQ(k.size(), 9u);
  for (int i = 0; i < 9; ++i) {
    EXPECT_NEAR(k[i].pixel.x(), 50.0 + (Bias(3 * i) - 0.5) * 80.0, 1e-4) << i;
    EXPECT_NEAR(k[i].pixel.y(), 40.0 + (Bias(3 * i + 1) - 0.5) * 80.0, 1e-4) << i;
    // Keypoint 0's confidence adds the normalised red channel (200 - 100) / 50 = 2.
    EXPECT_NEAR(k[i].confidence, Bias(3 * i + 2) + (i == 0 ? 2.0 : 0.0), 1e-5) << i;
  }
}

TEST_F(KeypointNetworkTest, ChannelOrderAndPixelCoordinatesFollowTheSpec) {
  KeypointNetworkSpec spec = Spec();
  spec.bgr = true;        // the first channel is blue: (10 - 100) / 50 = -1.8
  spec.normalised = false;  // outputs in input pixels of the 8 x 8 tensor
  KeypointNetwork network(model_, spec);
  const std::vector<NetworkKeypoint> k = network.Run(image_, region_);
  EXPECT_NEAR(k[0].confidence, 0.5 - 1.8, 1e-5);
  EXPECT_NEAR(k[1].pixel.x(), 50.0 + (0.2 / kSide - 0.5) * 80.0, 1e-4);
}

TEST_F(KeypointNetworkTest, ASpecThatDoesNotMatchTheOutputsIsBadInput) {
  KeypointNetworkSpec spec = Spec();
  spec.keypoints = 8;  // 24 values, the model has 27
  try {
    KeypointNetwork network(model_, spec);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("has 27 values"), std::string::npos) << e.what();
  }
  spec = Spec();
  spec.output = "heatmaps";
  EXPECT_THROW(KeypointNetwork(model_, spec), Error);
  spec = Spec();
  spec.confidences = false;  // 18 values
  EXPECT_THROW(KeypointNetwork(model_, spec), Error);
}

}  // namespace
}  // namespace hoikit
