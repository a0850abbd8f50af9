// The shared-board mode with boards whose corners carry ids (ChArUco, AprilGrid) end
// to end on a small rendered rig: render (the board cut by some views), detect partial
// views, calibrate each camera, bundle-adjust the rig and compare intrinsics and
// relative poses with the ground truth.
#include <gtest/gtest.h>

#include <cstdio>

#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/session/board_rig_folder.h"
#include "hoikit/io/session/session.h"
#include "hoikit/pipeline/board_rig_test_world.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;

class BoardKindsRig : public ::testing::TestWithParam<const char*> {};

TEST_P(BoardKindsRig, RecoversTheRenderedRig) {
  const testing::TempDir temp;  // HOIKIT_KEEP_TEST_FILES=1 keeps the rendered session
  const fs::path root = temp.path();
  const CalibrationBoard board = CalibrationBoard::Parse(GetParam());
  // Small and fast: 800x450 images.
  BoardRigSessionOptions options = testing::SmallBoardRigOptions(800, 450);
  options.world.target = board;
  const BoardRigSessionSummary written = WriteBoardRigSession(root, options);
  ASSERT_EQ(written.images, 45);
  EXPECT_GE(written.partial_views, 5);
  const auto cameras = testing::BoardRigImages(root);
  const CalibrateSummary calibration = CalibrateCameras(cameras, board, {});
  int partial_used = 0;
  for (const CameraCalibrationResult& c : calibration.cameras) {
    ASSERT_TRUE(c.ok) << c.name << ": " << c.failure;
    EXPECT_GE(c.intrinsics.views_used, 8) << c.name;
    for (const ViewResult& v : c.intrinsics.views) {
      partial_used += v.used && v.num_points < board.NumCorners();
    }
  }
  EXPECT_GE(partial_used, 3);
  const CompareSummary compare = testing::CalibrateAndCompareRig(root, calibration, board);
  for (const CameraComparison& c : compare.cameras) {
    std::printf("%s %s: %d partial views used; rot %.4f deg, trans %.3f mm, fx %.2e, "
                "cx %.3f px, cy %.3f px\n",
                GetParam(), c.name.c_str(), partial_used, c.pose.rot_err_deg,
                c.pose.trans_err_mm, c.intrinsics.fx_rel_err, c.intrinsics.cx_err_px,
                c.intrinsics.cy_err_px);
    // A small world (a third of the pixels, 15 moments): bounds 2.5x the issue's
    // targets for the 1280x720 40-moment set (0.05 deg, 0.5 mm, 0.1 %, 0.5 px).
    EXPECT_LE(c.pose.rot_err_deg, 0.12) << c.name;
    EXPECT_LE(c.pose.trans_err_mm, 1.2) << c.name;
    EXPECT_LE(c.intrinsics.fx_rel_err, 0.0025) << c.name;
    EXPECT_LE(std::abs(c.intrinsics.cx_err_px), 1.25) << c.name;
    EXPECT_LE(std::abs(c.intrinsics.cy_err_px), 1.25) << c.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Boards, BoardKindsRig,
                         ::testing::Values("charuco:6x5:0.04:0.03:DICT_4X4_50",
                                           "aprilgrid:4x3:0.05:0.3"));

// Session mode: session.yaml names a ChArUco board by its spec and `hoikit calibrate
// SESSION` calibrates every camera's calib/<camera>/ views of it (two cameras, 24
// rendered views each at 800x450, the board in about two thirds of them).
TEST(CalibrateSession, CalibratesWithTheChArUcoBoardOfSessionYaml) {
  const testing::TempDir temp;
  const fs::path rendered = temp / "rendered", session = temp / "session";
  const CalibrationBoard board = CalibrationBoard::Parse("charuco:6x5:0.04:0.03:DICT_4X4_50");
  BoardRigSessionOptions options = testing::SmallBoardRigOptions(800, 450);
  options.world.cameras = 2;
  options.world.moments = 24;
  options.world.target = board;
  WriteBoardRigSession(rendered, options);
  const BoardRigFolder folder(rendered);
  SessionSpec spec;
  spec.cameras = {"cam0", "cam1"};
  spec.image_width = 800;
  spec.image_height = 450;
  spec.marker_side_m = 0.03;
  spec.board = board;
  spec.calib_views = options.world.moments;
  const SessionLayout layout(session);
  fs::create_directories(session);
  WriteSessionSpec(layout.SessionYaml(), spec);
  for (const std::string& camera : spec.cameras) {
    fs::create_directories(layout.CalibDir(camera));
    for (int v = 0; v < options.world.moments; ++v) {
      fs::copy_file(folder.Image(camera, v), layout.CalibImage(camera, v));
    }
  }
  const CalibrateSummary summary = CalibrateSession(session, {});
  ASSERT_EQ(summary.cameras.size(), 2u);
  for (const CameraCalibrationResult& c : summary.cameras) {
    ASSERT_TRUE(c.ok) << c.name << ": " << c.failure;
    const Camera truth = ReadIntrinsicsYaml(folder.TrueIntrinsics(c.name)).camera;
    const Camera estimate = ReadIntrinsicsYaml(layout.Results().Intrinsics(c.name)).camera;
    const IntrinsicsError error = CompareIntrinsics(truth, estimate);
    std::printf("session %s: %d views, fx %.2e, cx %.3f px, cy %.3f px\n", c.name.c_str(),
                c.intrinsics.views_used, error.fx_rel_err, error.cx_err_px, error.cy_err_px);
    EXPECT_GE(c.intrinsics.views_used, 10) << c.name;
    // Each camera alone on the moments of a rig's world (most of them near the image
    // centre), 40 % of the 1280x720 set's pixels: gave up to 0.17 % and 2.7 px.
    EXPECT_LE(error.fx_rel_err, 0.005) << c.name;
    EXPECT_LE(std::abs(error.cx_err_px), 4.0) << c.name;
    EXPECT_LE(std::abs(error.cy_err_px), 4.0) << c.name;
  }
}

}  // namespace
}  // namespace hoikit
