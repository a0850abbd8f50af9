// The hand network's model-spec file (hand_network_spec_json.h): the documented
// example read back, and each kind of bad spec named by its key.
#include "hoikit/io/handover/hand_network_spec_json.h"

#include <gtest/gtest.h>

#include <string>

#include "hoikit/core/error.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

class HandNetworkSpecJson : public ::testing::Test {
 protected:
  // The field of the error reading `text`, or "no error".
  std::string FieldOf(const std::string& text) {
    testing::WriteText(path_, text);
    try {
      ReadHandNetworkSpec(path_);
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kBadInput) << e.what();
      EXPECT_EQ(e.where().file, path_.string()) << e.what();
      return e.where().field;
    }
    return "no error";
  }
  testing::TempDir dir_;
  std::filesystem::path path_ = dir_ / "hand.json";
};

TEST_F(HandNetworkSpecJson, ReadsTheDocumentedExample) {
  testing::WriteText(path_, R"({"model": "hmr.onnx",
    "input":  {"width": 224, "height": 192, "channels": "rgb",
               "mean": [123.7, 116.3, 103.5], "std": [58.4, 57.1, 57.4], "box_scale": 2.5},
    "output": {"names": ["mano", "cam"], "size": 61, "type": "mano",
               "pose_offset": 0, "shape_offset": 48, "shape_size": 10,
               "camera_offset": 58, "hand_mean": "added", "mirror_left": false}})");
  const HandNetworkSpec spec = ReadHandNetworkSpec(path_);
  EXPECT_EQ(spec.model, dir_.path() / "hmr.onnx");
  EXPECT_EQ(spec.source, path_.string());
  EXPECT_EQ(spec.width, 224);
  EXPECT_EQ(spec.height, 192);
  EXPECT_DOUBLE_EQ(spec.mean[1], 116.3);
  EXPECT_DOUBLE_EQ(spec.std[2], 57.4);
  EXPECT_DOUBLE_EQ(spec.box_scale, 2.5);
  EXPECT_EQ(spec.outputs, (std::vector<std::string>{"mano", "cam"}));
  EXPECT_EQ(spec.size, 61);
  EXPECT_EQ(spec.type, HandNetworkOutput::kMano);
  EXPECT_EQ(spec.camera_offset, 58);
  EXPECT_FALSE(spec.flat_hand_mean);
  EXPECT_FALSE(spec.mirror_left);

  testing::WriteText(path_, R"({"model": "/m/kp.onnx", "input": {"width": 8, "height": 8},
    "output": {"names": "joints", "size": 63, "type": "keypoints", "order": "mano"}})");
  const HandNetworkSpec keypoints = ReadHandNetworkSpec(path_);
  EXPECT_EQ(keypoints.model, "/m/kp.onnx");
  EXPECT_EQ(keypoints.type, HandNetworkOutput::kKeypoints);
  EXPECT_EQ(keypoints.outputs, std::vector<std::string>{"joints"});
  EXPECT_TRUE(keypoints.mano_order);
  EXPECT_EQ(keypoints.keypoint_dims, 3);
}

TEST_F(HandNetworkSpecJson, NamesTheBadKey) {
  const std::string in = R"("model": "m.onnx", "input": {"width": 8, "height": 8})";
  EXPECT_EQ(FieldOf("{" + in + R"(, "output": {"type": "mano"}})"), "output.size");
  EXPECT_EQ(FieldOf("{" + in + R"(, "output": {"size": 58}})"), "output.type");
  EXPECT_EQ(FieldOf(R"({"input": {"width": 8, "height": 8},
                        "output": {"size": 58, "type": "mano"}})"),
            "model");
  EXPECT_EQ(FieldOf("{" + in + R"(, "output": {"size": 57, "type": "mano"}})"),
            "output.shape_offset");  // 48 + 10 values do not fit in 57
  EXPECT_EQ(FieldOf("{" + in + R"(, "output": {"size": 58, "type": "mano",
                                               "camera_offset": 57}})"),
            "output.camera_offset");
  EXPECT_EQ(FieldOf("{" + in + R"(, "output": {"size": 58, "type": "mano",
                                               "keypoint_dims": 3}})"),
            "output.keypoint_dims");
  EXPECT_EQ(FieldOf("{" + in + R"(, "output": {"size": 58, "type": "mano",
                                               "hand_mean": "mean"}})"),
            "output.hand_mean");
  EXPECT_EQ(FieldOf("{" + in + R"(, "output": {"size": 42, "type": "keypoints",
                                               "keypoint_dims": 3}})"),
            "output.keypoint_offset");
  EXPECT_EQ(
      FieldOf("{" + in + R"(, "output": {"size": 58, "type": "mano", "names": []}})"),
      "output.names");
  EXPECT_EQ(
      FieldOf(R"({"model": "m.onnx", "input": {"width": 8, "height": 8, "box_scale": 0.5},
                        "output": {"size": 58, "type": "mano"}})"),
      "input.box_scale");
  EXPECT_EQ(
      FieldOf("{" + in + R"(, "output": {"size": 58, "type": "mano"}, "extra": 1})"),
      "extra");
  EXPECT_EQ(FieldOf("{" + in + R"(, "output": {"size": 58, "type": "mano"}})"),
            "no error");
}

}  // namespace
}  // namespace hoikit
