#include "hoikit/pipeline/calibrate_stage.h"

#include <gtest/gtest.h>

#include <fstream>

#include "hoikit/core/error.h"
#include "hoikit/pipeline/calibrate_images_stage.h"
#include "hoikit/testing/rendered_board.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;

class CalibrateStageTest : public ::testing::Test {
 protected:
  // `n` views of board_ in folder `name`, at varied tilts and positions.
  std::vector<fs::path> WriteViews(const std::string& name, int n) {
    return testing::WriteBoardViews(dir_ / name, board_, n);
  }

  Chessboard board_{7, 5, 0.03};
  const testing::TempDir temp_;
  const fs::path dir_ = temp_.path();
};

TEST_F(CalibrateStageTest, CorruptImagesAreNamedAndSkipped) {
  std::vector<fs::path> images = WriteViews("cam", 8);
  // A truncated PNG and a file that is not an image at all.
  std::ifstream in(images[0], std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(dir_ / "cam" / "100_truncated.png", std::ios::binary)
      << bytes.substr(0, bytes.size() / 3);
  std::ofstream(dir_ / "cam" / "101_junk.png") << "not a png";
  images = ListImages(dir_ / "cam");
  ASSERT_EQ(images.size(), 10u);
  const CameraCalibrationResult result = CalibrateCameraImages("cam", images, board_, {});
  ASSERT_TRUE(result.ok) << result.failure;
  ASSERT_EQ(result.unreadable.size(), 2u);
  EXPECT_NE(result.unreadable[0].find("100_truncated.png"), std::string::npos);
  EXPECT_NE(result.unreadable[1].find("101_junk.png"), std::string::npos);
  EXPECT_EQ(result.intrinsics.views_used, 8);
  EXPECT_NEAR(result.intrinsics.camera.fx(), 600.0, 3.0);
  EXPECT_LT(result.intrinsics.stats.rms_px, 0.2);
}

TEST_F(CalibrateStageTest, CameraWithTooFewViewsFailsAlone) {
  const std::vector<fs::path> good = WriteViews("good", 8);
  const std::vector<fs::path> few = WriteViews("few", 3);
  const CalibrateSummary summary =
      CalibrateCameras({{"good", good}, {"few", few}}, board_, {});
  ASSERT_EQ(summary.cameras.size(), 2u);
  EXPECT_TRUE(summary.cameras[0].ok);
  EXPECT_FALSE(summary.cameras[1].ok);
  EXPECT_NE(summary.cameras[1].failure.find("at least 5"), std::string::npos)
      << summary.cameras[1].failure;
  EXPECT_EQ(summary.NumFailed(), 1);
}

TEST_F(CalibrateStageTest, WrongBoardSizeGivesAHint) {
  const std::vector<fs::path> images = WriteViews("cam", 5);
  const Chessboard wrong{8, 6, 0.03};
  const CameraCalibrationResult result = CalibrateCameraImages("cam", images, wrong, {});
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.failure.find("not found in any"), std::string::npos) << result.failure;
  EXPECT_NE(result.hint.find("wrong COLSxROWS"), std::string::npos) << result.hint;
  EXPECT_NE(result.hint.find("7x5"), std::string::npos) << result.hint;
}

// The right camera's views named one moment off (its view of moment k saved as k+1):
// no board pose per moment fits both, so no rig may be written (calib/board_rig.h);
// each camera's own intrinsics are.
TEST_F(CalibrateStageTest, MisPairedStereoFoldersWriteNoRig) {
  const int n = 8;
  testing::WriteBoardViews(dir_ / "left", board_, n, 0);
  const std::vector<fs::path> right = testing::WriteBoardViews(dir_ / "tmp", board_, n, 1);
  fs::create_directories(dir_ / "right");
  for (int i = 0; i < n; ++i) {
    fs::rename(right[i], dir_ / "right" / right[(i + 1) % n].filename());
  }
  const fs::path out = dir_ / "out" / "rig.yaml";
  const CalibrateImagesSummary summary = CalibrateImageFolders(
      {{"left", dir_ / "left"}, {"right", dir_ / "right"}}, board_, out, {});
  ASSERT_EQ(summary.calibration.NumFailed(), 0);
  EXPECT_FALSE(summary.board_rig.ok);
  EXPECT_FALSE(summary.Complete());
  EXPECT_NE(summary.board_rig.failure.find(
                "views of left and right do not show the same board pose: are they "
                "paired?"),
            std::string::npos)
      << summary.board_rig.failure;
  EXPECT_FALSE(summary.wrote_out);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "rig_left.yaml"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "rig_right.yaml"));
  // Paired as rendered, the same images give the rig (60 mm baseline).
  fs::remove_all(dir_ / "right");
  testing::WriteBoardViews(dir_ / "right", board_, n, 1);
  const CalibrateImagesSummary paired = CalibrateImageFolders(
      {{"left", dir_ / "left"}, {"right", dir_ / "right"}}, board_, out, {});
  ASSERT_TRUE(paired.board_rig.ok) << paired.board_rig.failure;
  EXPECT_TRUE(paired.Complete());
  EXPECT_NEAR(paired.board_rig.rig.cameras[1].baseline_m, 0.06, 1e-3);
  EXPECT_TRUE(fs::exists(out));
}

TEST(CheckCalibrationOutPath, AcceptsOnlyYamlNames) {
  EXPECT_NO_THROW(CheckCalibrationOutPath("rig.yaml"));
  EXPECT_NO_THROW(CheckCalibrationOutPath("dir/left.YML"));
  for (const char* name : {"rig.json", "rig.xml", "rig", "rig.yaml.txt"}) {
    try {
      CheckCalibrationOutPath(name);
      ADD_FAILURE() << name << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kUsage) << name;
      EXPECT_NE(e.message().find(name), std::string::npos) << e.message();
    }
  }
}

}  // namespace
}  // namespace hoikit
