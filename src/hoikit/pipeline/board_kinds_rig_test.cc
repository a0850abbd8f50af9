// The shared-board mode with boards whose corners carry ids (ChArUco, AprilGrid) end
// to end on a small rendered rig: render (the board cut by some views), detect partial
// views, calibrate each camera, bundle-adjust the rig and compare intrinsics and
// relative poses with the ground truth.
#include <gtest/gtest.h>

#include <cstdio>

#include "hoikit/pipeline/board_rig_stage.h"
#include "hoikit/pipeline/compare_stage.h"
#include "hoikit/pipeline/simulate_board_rig_stage.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;

class BoardKindsRig : public ::testing::TestWithParam<const char*> {};

TEST_P(BoardKindsRig, RecoversTheRenderedRig) {
  const testing::TempDir temp;  // HOIKIT_KEEP_TEST_FILES=1 keeps the rendered session
  const fs::path root = temp.path();
  const CalibrationBoard board = CalibrationBoard::Parse(GetParam());
  BoardRigSessionOptions options;
  // Small and fast: 800x450 images, 3 cameras, 15 moments.
  options.world.target = board;
  options.world.cameras = 3;
  options.world.moments = 15;
  options.world.lens.width = 800;
  options.world.lens.height = 450;
  options.world.arc_radius_m = 0.55;
  options.world.volume_half_z_m = 0.1;
  const BoardRigSessionSummary written = WriteBoardRigSession(root, options);
  ASSERT_EQ(written.images, 45);
  EXPECT_GE(written.partial_views, 5);

  std::vector<std::pair<std::string, std::vector<fs::path>>> cameras;
  for (int c = 0; c < 3; ++c) {
    const std::string name = "cam" + std::to_string(c);
    cameras.emplace_back(name, ListImages(root / "images" / name));
  }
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
  const BoardRigStageResult rig = CalibrateRigFromBoard(calibration, board, {});
  ASSERT_TRUE(rig.ok) << rig.failure;
  EXPECT_TRUE(rig.rig.unconnected.empty());
  WriteBoardRigYaml(root / "results" / "rig.yaml", calibration, rig);
  const CompareSummary compare =
      CompareRigFiles(root / "results" / "rig.yaml", root / "ground_truth" / "rig.yaml");
  ASSERT_EQ(compare.cameras.size(), 3u);
  for (const CameraComparison& c : compare.cameras) {
    ASSERT_TRUE(c.has_pose) << c.name;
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
