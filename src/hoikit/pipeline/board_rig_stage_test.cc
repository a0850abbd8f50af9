// The shared-board mode end to end on a small rendered rig (sim/board_rig_session.h):
// render, detect, calibrate each camera, bundle-adjust the rig, write the rig YAML and
// compare it with the ground truth, as `hoikit calibrate --images` and `hoikit compare
// --rig --truth` do.
#include "hoikit/pipeline/board_rig_stage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "hoikit/io/calibration/corners_csv.h"
#include "hoikit/pipeline/board_rig_test_world.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;

TEST(BoardRigStage, RecoversTheRenderedRigsRelativePoses) {
  const testing::TempDir temp;  // HOIKIT_KEEP_TEST_FILES=1 keeps the rendered session
  const fs::path root = temp.path();
  // Small and fast: 640x360 images (the board closer, so its squares stay ~15 px wide).
  const BoardRigSessionOptions options = testing::SmallBoardRigOptions(640, 360);
  const BoardRigSessionSummary written = WriteBoardRigSession(root, options);
  ASSERT_EQ(written.images, 45);
  ASSERT_GE(written.moments_seen_by_all, 3);
  const auto cameras = testing::BoardRigImages(root);
  const Chessboard& board = options.world.board.board;
  const CalibrateSummary calibration = CalibrateCameras(cameras, board, {});
  std::printf("render %.2f s, calibrate %.2f s (detection %.2f s)\n",
              written.seconds_render, calibration.seconds,
              calibration.cameras[0].detect_s);
  for (const CameraCalibrationResult& c : calibration.cameras) {
    ASSERT_TRUE(c.ok) << c.name << ": " << c.failure;
    // Only the moments whose board is whole in the image can be found.
    EXPECT_GE(c.intrinsics.views_used, 8) << c.name;
  }
  // Calibration RMS at the noise floor: within 1.2x the RMS of the detected corners
  // against the true ones, either corner order (a 180-degree ambiguity).
  for (const CameraCalibrationResult& c : calibration.cameras) {
    double sum_sq = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < c.images.size(); ++i) {
      if (c.corners[i].empty()) continue;
      const fs::path truth_path = root / "ground_truth" / "calib" / c.name /
                                  (c.images[i].stem().string() + ".csv");
      const std::vector<BoardCornerPx> truth = ReadBoardCornersCsv(truth_path);
      ASSERT_EQ(truth.size(), c.corners[i].size()) << truth_path;
      double forward = 0.0, backward = 0.0;
      const std::size_t n = truth.size();
      for (std::size_t k = 0; k < n; ++k) {
        forward += (c.corners[i][truth[k].index] - truth[k].pixel).squaredNorm();
        backward += (c.corners[i][n - 1 - truth[k].index] - truth[k].pixel).squaredNorm();
      }
      sum_sq += std::min(forward, backward);
      count += static_cast<int>(n);
    }
    const double detect_rms = std::sqrt(sum_sq / count);
    std::printf("%s: calibration RMS %.4f px, detector %.4f px (ratio %.2f)\n",
                c.name.c_str(), c.intrinsics.stats.rms_px, detect_rms,
                c.intrinsics.stats.rms_px / detect_rms);
    EXPECT_LE(c.intrinsics.stats.rms_px, 1.2 * detect_rms) << c.name;
  }

  const CompareSummary compare = testing::CalibrateAndCompareRig(root, calibration, board);
  EXPECT_EQ(compare.reference, "cam0");
  ASSERT_EQ(compare.cameras.size(), 3u);
  for (const CameraComparison& c : compare.cameras) {
    std::printf("%s: rot %.4f deg, trans %.3f mm, fx %.2e, cx %.3f px, dist %.3f px\n",
                c.name.c_str(), c.pose.rot_err_deg, c.pose.trans_err_mm,
                c.intrinsics.fx_rel_err, c.intrinsics.cx_err_px,
                c.intrinsics.dist_max_px);
    // A third of the default world's resolution and views: this world gives up to
    // 0.05 deg, 0.5 mm and 4e-4; the bounds leave 2.5x (the targets of 0.05 deg
    // and 0.5 mm are for the default world, measured in docs/sim_board_rig.md).
    EXPECT_LE(c.pose.rot_err_deg, 0.12) << c.name;
    EXPECT_LE(c.pose.trans_err_mm, 1.2) << c.name;
    EXPECT_LE(c.intrinsics.fx_rel_err, 0.001) << c.name;
  }
  EXPECT_EQ(compare.cameras[0].pose.rot_err_deg, 0.0);
}

}  // namespace
}  // namespace hoikit
