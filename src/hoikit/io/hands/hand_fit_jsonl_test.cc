// The hand fit and true-mesh JSON lines: what is written is read back, and a value of
// the wrong type or size is bad input naming the file, line and key.
#include "hoikit/io/hands/hand_fit_jsonl.h"

#include <gtest/gtest.h>

#include <fstream>

#include "hoikit/io/hands/mesh_truth_jsonl.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

FittedRow Row(std::int64_t frame) {
  FittedRow row;
  row.frame = frame;
  row.t = 0.25 * frame;
  FittedHandRecord h;
  h.side = HandSide::kLeft;
  h.space.pca_components = 6;
  h.shape = Eigen::VectorXd::LinSpaced(10, -1.0, 1.0);
  h.fit.global_rotation = {0.1, -0.2, 0.3};
  h.fit.hand_pose = Eigen::VectorXd::LinSpaced(6, 0.0, 0.5);
  h.fit.translation = {0.01, 0.02, 0.5};
  for (int k = 0; k < kNumHandKeypoints; ++k) h.fit.keypoints[k] = {0.001 * k, 0.0, 0.4};
  h.fit.num_observations = 120;
  h.fit.reprojection_px = 1.5;
  h.fit.num_keypoints3d = 21;
  h.fit.keypoint3d_m = 0.002;
  row.hands.push_back(h);
  return row;
}

// The message of reading `path` after replacing `from` by `to` in its line `line`.
template <typename Read>
std::string CorruptedMessage(const std::filesystem::path& path, const std::string& from,
                             const std::string& to, Read read) {
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  std::ofstream(path) << text;
  return testing::ErrorMessage(read);
}

TEST(HandFitJsonl, RoundTrip) {
  const testing::TempDir dir;
  const auto path = dir / "hands" / "hand_fit.jsonl";
  WriteHandFitJsonl(path, {Row(3), Row(4)});
  const std::vector<FittedRow> rows = ReadHandFitJsonl(path);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].frame, 4);
  EXPECT_DOUBLE_EQ(rows[1].t, 1.0);
  const FittedHandRecord& h = rows[0].hands.at(0);
  EXPECT_EQ(h.side, HandSide::kLeft);
  EXPECT_EQ(h.space.pca_components, 6);
  EXPECT_TRUE(h.shape.isApprox(Row(3).hands[0].shape));
  EXPECT_EQ(h.fit.hand_pose.size(), 6);
  EXPECT_DOUBLE_EQ(h.fit.keypoints[20].x(), 0.02);
  EXPECT_DOUBLE_EQ(h.fit.keypoint3d_m, 0.002);
  EXPECT_EQ(h.fit.num_observations, 120);
}

TEST(HandFitJsonl, WrongTypesAreBadInputNamingLineAndKey) {
  const testing::TempDir dir;
  const auto path = dir / "hand_fit.jsonl";
  const auto read = [&] { ReadHandFitJsonl(path); };
  for (const auto& [from, to, key] :
       {std::tuple{"\"shape\":[-1.0", "\"shape\":[\"-1\"", "hands[0].shape[0]"},
        std::tuple{"\"translation\":[0.01,", "\"translation\":[", "hands[0].translation"},
        std::tuple{"\"side\":\"left\"", "\"side\":3", "hands[0].side"},
        std::tuple{"\"observations\":120", "\"observations\":1.5",
                   "hands[0].residuals.observations"},
        std::tuple{"\"pca_components\":6", "\"pca_components\":true",
                   "hands[0].pose_space.pca_components"},
        std::tuple{"\"frame\":4", "\"frame\":null", "frame"}}) {
    WriteHandFitJsonl(path, {Row(3), Row(4)});
    const std::string message = CorruptedMessage(path, from, to, read);
    const std::string line = key == std::string("frame") ? ":2:" : ":1:";
    EXPECT_NE(message.find("hand_fit.jsonl" + line), std::string::npos) << message;
    EXPECT_NE(message.find(key), std::string::npos) << message;
  }
  // The pose has the pose space's size.
  WriteHandFitJsonl(path, {Row(3)});
  const std::string message =
      CorruptedMessage(path, "\"pca_components\":6", "\"pca_components\":0", read);
  EXPECT_NE(message.find("hands[0].hand_pose"), std::string::npos) << message;
}

TEST(MeshTruthJsonl, WrongTypesAreBadInputNamingLineAndKey) {
  const testing::TempDir dir;
  MeshHandTruth h;
  h.model = "test";
  h.parameters.shape = Eigen::VectorXd::Zero(10);
  h.parameters.hand_pose = Eigen::VectorXd::Zero(45);
  h.vertices = Eigen::Matrix3Xd::Constant(3, 4, 0.5);
  WriteMeshTruthJsonl(dir.path(), {0.0, 0.1}, {{std::nullopt, h}, {h, h}});
  const MeshTruthFrames frames = ReadMeshTruthJsonl(dir.path());
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_FALSE(frames[0][0]);
  ASSERT_TRUE(frames[1][0]);
  EXPECT_EQ(frames[1][0]->vertices.cols(), 4);
  EXPECT_DOUBLE_EQ(frames[1][0]->vertices(2, 3), 0.5);
  const std::string message =
      CorruptedMessage(MeshTruthPath(dir.path()), "[0.5,0.5,0.5]", "[0.5,{},0.5]",
                       [&] { ReadMeshTruthJsonl(dir.path()); });
  EXPECT_NE(message.find("hand_meshes.jsonl:1:"), std::string::npos) << message;
  EXPECT_NE(message.find("hands[0].vertices[0][1]"), std::string::npos) << message;
}

}  // namespace
}  // namespace hoikit
