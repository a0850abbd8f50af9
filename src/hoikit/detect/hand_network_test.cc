// The runner for a user's hand network on tiny ONNX graphs this test writes itself
// (testing/tiny_onnx.h): constant outputs, 58 MANO values (48 pose + 10 shape, seed
// 002's HMR) and a weak-perspective camera (s, tx, ty), whose hand is then exactly the
// stand-in model's forward pass of those values; and specs that do not match.
#include "hoikit/detect/hand_network.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/hand/standin_hand.h"
#include "hoikit/testing/temp_dir.h"
#include "hoikit/testing/tiny_onnx.h"

namespace hoikit {
namespace {

constexpr int kHandInputSide = 8;

// Known outputs: a bent hand (pose values up to 0.3 rad) and a shape.
std::vector<float> ManoValues() {
  std::vector<float> v(58);
  for (int i = 0; i < 48; ++i) v[i] = static_cast<float>(0.3 * std::sin(1.7 * i + 0.4));
  for (int i = 0; i < 10; ++i) v[48 + i] = static_cast<float>(0.8 * std::cos(0.9 * i));
  return v;
}
const std::vector<float> kCamera = {6.0f, 0.02f, -0.03f};  // s (1/m), tx, ty (m)

class HandNetworkTest : public ::testing::Test {
 protected:
  HandNetworkSpec Spec(std::vector<std::string> outputs = {"mano"}, int size = 58) const {
    HandNetworkSpec spec;
    spec.source = "hand_spec.json";
    spec.model = model_;
    spec.width = spec.height = kHandInputSide;
    spec.outputs = std::move(outputs);
    spec.size = size;
    return spec;
  }
  // The stand-in's forward pass of the known values for `side`, translated by t.
  PosedHandMesh Expected(HandSide side, const Eigen::Vector3d& t) const {
    const std::vector<float> v = ManoValues();
    HandMeshParameters p;
    for (int i = 0; i < 3; ++i) p.global_rotation(i) = v[i];
    p.hand_pose.resize(45);
    for (int i = 0; i < 45; ++i) p.hand_pose(i) = v[3 + i];
    p.shape.resize(10);
    for (int i = 0; i < 10; ++i) p.shape(i) = v[48 + i];
    p.translation = t;
    HandPoseSpace space;
    space.flat_hand_mean = true;
    return PoseHandMesh(*models_[side == HandSide::kLeft ? 0 : 1], space, p);
  }

  testing::TempDir dir_;
  std::filesystem::path model_ =
      testing::WriteAffineOnnx(dir_.path() / "hand.onnx", 3, kHandInputSide, kHandInputSide,
                               {{"mano", ManoValues(), {}}, {"cam", kCamera, {}}});
  HandMeshModelPair models_ = {
      std::make_shared<const HandMeshModel>(StandInHandArrays(HandSide::kLeft)),
      std::make_shared<const HandMeshModel>(StandInHandArrays(HandSide::kRight))};
  cv::Mat image_ = cv::Mat(480, 640, CV_8UC3, cv::Scalar(180, 120, 90));
  CropRegion crop_ = HandCropOfBox({260.0, 170.0}, {340.0, 230.0}, 1.5);  // 120 px side
  Camera camera_ =
      Camera::Pinhole(CameraModel::kOpenCV, 640, 480, 500.0, 520.0, 320.0, 240.0);
};

TEST_F(HandNetworkTest, HandCropOfBoxIsSquareAboutTheBox) {
  EXPECT_DOUBLE_EQ(crop_.center.x(), 300.0);
  EXPECT_DOUBLE_EQ(crop_.center.y(), 200.0);
  EXPECT_DOUBLE_EQ(crop_.width, 120.0);
  EXPECT_DOUBLE_EQ(crop_.height, 120.0);
}

TEST_F(HandNetworkTest, ManoOutputsGiveTheModelsKeypointsRootRelative) {
  HandNetwork network(Spec(), models_);
  const HandNetworkResult r = network.Run(image_, crop_, HandSide::kRight, &camera_);
  ASSERT_TRUE(r.keypoints);
  EXPECT_FALSE(r.in_camera);  // no camera_offset in the spec
  const std::vector<float> v = ManoValues();
  for (int i = 0; i < 48; ++i) EXPECT_EQ(r.full_pose(i), static_cast<double>(v[i])) << i;
  for (int i = 0; i < 10; ++i) EXPECT_EQ(r.shape(i), static_cast<double>(v[48 + i])) << i;
  const PosedHandMesh expected = Expected(HandSide::kRight, Eigen::Vector3d::Zero());
  const Eigen::Vector3d wrist = expected.keypoints[kWrist];
  EXPECT_LT(r.translation.norm(), 1.0);
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    EXPECT_LT(((*r.keypoints)[k] - (expected.keypoints[k] - wrist)).norm(), 1e-9) << k;
  }
  EXPECT_LT((*r.keypoints)[kWrist].norm(), 1e-15);
  // The mesh through the model with the result's parameters: the keypoints' frame.
  const PosedHandMesh mesh = PoseHandMesh(*models_[1], r.space, r.Parameters());
  const Eigen::Matrix3Xd shifted = expected.vertices.colwise() - wrist;
  EXPECT_LT((mesh.vertices - shifted).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(HandNetworkTest, AWeakPerspectiveCameraPlacesTheHandInTheCameraFrame) {
  HandNetworkSpec spec = Spec({"mano", "cam"}, 61);
  spec.camera_offset = 58;
  HandNetwork network(spec, models_);
  const HandNetworkResult r = network.Run(image_, crop_, HandSide::kRight, &camera_);
  ASSERT_TRUE(r.in_camera);
  const double s = kCamera[0], tx = kCamera[1], ty = kCamera[2], b = 120.0, f = 510.0;
  EXPECT_NEAR(r.translation.x(), tx + 2.0 * (300.0 - 320.0) / (s * b), 1e-7);
  EXPECT_NEAR(r.translation.y(), ty + 2.0 * (200.0 - 240.0) / (s * b), 1e-7);
  EXPECT_NEAR(r.translation.z(), 2.0 * f / (s * b), 1e-6);
  // The model's origin projects where the weak-perspective camera puts it (focal lengths
  // equal: the camera's mean focal length is what the scale says).
  const Camera square =
      Camera::Pinhole(CameraModel::kOpenCV, 640, 480, 510.0, 510.0, 320.0, 240.0);
  const HandNetworkResult q = network.Run(image_, crop_, HandSide::kRight, &square);
  const Eigen::Vector2d expected_px =
      crop_.center + 0.5 * b * s * Eigen::Vector2d(tx, ty);
  EXPECT_LT((square.ImgFromCam(q.translation) - expected_px).norm(), 1e-4);
  const PosedHandMesh expected = Expected(HandSide::kRight, r.translation);
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    EXPECT_LT(((*r.keypoints)[k] - expected.keypoints[k]).norm(), 1e-9) << k;
  }
}

TEST_F(HandNetworkTest, ALeftHandIsTheMirroredRightHand) {
  HandNetwork network(Spec(), models_);
  const HandNetworkResult right = network.Run(image_, crop_, HandSide::kRight, nullptr);
  const HandNetworkResult left = network.Run(image_, crop_, HandSide::kLeft, nullptr);
  EXPECT_EQ(left.side, HandSide::kLeft);
  const Eigen::Vector3d mirror(-1.0, 1.0, 1.0);
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    EXPECT_LT(((*left.keypoints)[k] - (*right.keypoints)[k].cwiseProduct(mirror)).norm(),
              1e-9)
        << k;
  }
}

TEST_F(HandNetworkTest, ThreeDimensionalKeypointOutputsAreReorderedAndRootRelative) {
  std::vector<float> values(63);
  for (int i = 0; i < 63; ++i) values[i] = 0.01f * static_cast<float>(i);
  const auto model = testing::WriteAffineOnnx(dir_.path() / "kp.onnx", 3, kHandInputSide, kHandInputSide,
                                              {{"joints", values, {}}});
  HandNetworkSpec spec = Spec({}, 63);
  spec.model = model;
  spec.type = HandNetworkOutput::kKeypoints;
  spec.mano_order = true;
  HandNetwork network(spec, models_);
  const HandNetworkResult r = network.Run(image_, crop_, HandSide::kRight, nullptr);
  ASSERT_TRUE(r.keypoints);
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    const int m = kMano21OfKeypoint[k];  // MANO-21 index m: values 3m .. 3m + 2
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR((*r.keypoints)[k](c), values[3 * m + c] - values[c], 1e-7) << k;
    }
  }
}

void ExpectBadInput(const HandNetworkSpec& spec, const HandMeshModelPair& models,
                    const std::string& field, const std::string& text) {
  try {
    HandNetwork network(spec, models);
    FAIL() << "no error for " << field;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput) << e.what();
    EXPECT_EQ(e.where().file, "hand_spec.json") << e.what();
    EXPECT_EQ(e.where().field, field) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST_F(HandNetworkTest, ASpecThatDoesNotMatchTheNetworkIsBadInputNamingItsKey) {
  // 57 values in the spec, the graph gives 58.
  HandNetworkSpec spec = Spec({"mano"}, 57);
  spec.shape_size = 9;
  ExpectBadInput(spec, models_, "output.size", "gives 58 values");
  // An input of 16 x 16 where the graph takes 8 x 8.
  spec = Spec();
  spec.width = spec.height = 16;
  ExpectBadInput(spec, models_, "input.width", "hand.onnx");
  // An output the graph does not have.
  ExpectBadInput(Spec({"mano", "betas"}, 68), models_, "output.names",
                 "no output 'betas'");
  // Blocks outside the outputs.
  spec = Spec();
  spec.shape_offset = 50;
  ExpectBadInput(spec, models_, "output.shape_offset", "does not fit");
  spec = Spec();
  spec.camera_offset = 56;
  ExpectBadInput(spec, models_, "output.camera_offset", "does not fit");
  // More shape values than the model has directions.
  spec = Spec({"mano", "cam"}, 61);
  spec.shape_size = 13;
  ExpectBadInput(spec, models_, "output.shape_size", "10 shape directions");
}

}  // namespace
}  // namespace hoikit
