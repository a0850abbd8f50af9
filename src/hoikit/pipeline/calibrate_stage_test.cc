#include "hoikit/pipeline/calibrate_stage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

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

// The default detector (kAuto) on two cameras: one sees the board clearly, the other
// through a hard shadow (half the light) across the board, in which the
// global-threshold classic search rarely finds it and SB nearly always does. The first stays
// classic-first, the second switches to SB after its allowed misses (the batch that
// reached them done with classic first too), and both calibrate to the true
// intrinsics. Where both find a board the corners are SB's own to 1e-3 px (in either
// order: a 7x5 board's colours do not fix it, chessboard_detection.h).
TEST_F(CalibrateStageTest, ACameraWhoseClassicSearchFailsSwitchesToSbAndStillCalibrates) {
  const int n = 12;
  const std::vector<fs::path> clear = testing::WriteBoardViews(dir_ / "clear", board_, n, 0);
  const std::vector<fs::path> shaded = testing::WriteBoardViews(dir_ / "shaded", board_, n, 1);
  for (const fs::path& path : shaded) {
    cv::Mat image = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
    for (int y = 0; y < image.rows; ++y) {
      for (int x = 0; x < image.cols; ++x) {
        if (x + 0.3 * y < 380) image.at<std::uint8_t>(y, x) /= 2;  // the shadow
      }
    }
    cv::imwrite(path.string(), image);
  }
  CalibrateOptions options;
  ASSERT_EQ(options.detection.chessboard.detector, ChessboardDetector::kAuto);
  const ChessboardChoiceOptions choice = options.detection.chessboard_choice;
  const CalibrateSummary summary =
      CalibrateCameras({{"clear", clear}, {"shaded", shaded}}, board_, options);
  const CameraCalibrationResult& a = summary.cameras[0];
  const CameraCalibrationResult& b = summary.cameras[1];
  std::printf("boards by classic / sb: clear %d / %d, shaded %d / %d\n",
              a.boards_by_classic, a.boards_by_sb, b.boards_by_classic, b.boards_by_sb);
  ASSERT_TRUE(a.ok) << a.failure;
  ASSERT_TRUE(b.ok) << b.failure;
  EXPECT_FALSE(a.detector_switched);
  EXPECT_EQ(a.boards_by_classic, n);
  // Measured: classic 1, SB 10, one view found by neither.
  EXPECT_TRUE(b.detector_switched);
  EXPECT_LE(b.boards_by_classic, choice.batch_size);
  EXPECT_GE(b.boards_by_classic + b.boards_by_sb, n - 2);
  for (int camera = 0; camera < 2; ++camera) {
    const Camera& estimate = summary.cameras[camera].intrinsics.camera;
    const Eigen::Matrix3d truth = testing::StereoK(camera);
    EXPECT_NEAR(estimate.fx() / truth(0, 0), 1.0, 5e-3) << camera;
    EXPECT_NEAR(estimate.params[2], truth(0, 2), 2.0) << camera;
    EXPECT_NEAR(estimate.params[3], truth(1, 2), 2.0) << camera;
  }
  options.detection.chessboard.detector = ChessboardDetector::kSectorBased;
  const CameraCalibrationResult sb = CalibrateCameraImages("clear", clear, board_, options);
  ASSERT_EQ(sb.corners.size(), a.corners.size());
  for (std::size_t v = 0; v < sb.corners.size(); ++v) {
    const std::vector<Eigen::Vector2d>& mine = a.corners[v];
    ASSERT_EQ(sb.corners[v].size(), mine.size()) << v;
    double same = 0.0, reversed = 0.0;
    for (std::size_t k = 0; k < mine.size(); ++k) {
      same = std::max(same, (sb.corners[v][k] - mine[k]).norm());
      reversed = std::max(reversed, (sb.corners[v][k] - mine[mine.size() - 1 - k]).norm());
    }
    EXPECT_LT(std::min(same, reversed), 1e-3) << "view " << v;
  }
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
