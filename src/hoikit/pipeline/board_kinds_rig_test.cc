// The shared-board mode with boards whose corners carry ids (ChArUco, AprilGrid) end
// to end on a small rendered rig: render (the board cut by some views), detect partial
// views, calibrate each camera, bundle-adjust the rig and compare intrinsics and
// relative poses with the ground truth.
#include <gtest/gtest.h>

#include <cstdio>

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

}  // namespace
}  // namespace hoikit
