// For the shared-board tests: a small rendered board rig (3 cameras on a 0.55 m arc,
// 15 moments, the board within ±0.1 m of the arc's centre in depth), each camera's
// images as the calibration takes them, and the written rig compared with the truth.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "hoikit/pipeline/board_rig_stage.h"
#include "hoikit/pipeline/compare_stage.h"
#include "hoikit/pipeline/simulate_board_rig_stage.h"

namespace hoikit::testing {

inline constexpr int kBoardRigCameras = 3;

// The world at width x height pixels (45 images in all).
inline BoardRigSessionOptions SmallBoardRigOptions(int width, int height) {
  BoardRigSessionOptions options;
  options.world.cameras = kBoardRigCameras;
  options.world.moments = 15;
  options.world.lens.width = width;
  options.world.lens.height = height;
  options.world.arc_radius_m = 0.55;
  options.world.volume_half_z_m = 0.1;
  return options;
}

// (camera name, its images) of the session written at `root`.
inline std::vector<std::pair<std::string, std::vector<std::filesystem::path>>> BoardRigImages(
    const std::filesystem::path& root) {
  std::vector<std::pair<std::string, std::vector<std::filesystem::path>>> cameras;
  for (int c = 0; c < kBoardRigCameras; ++c) {
    const std::string name = "cam" + std::to_string(c);
    cameras.emplace_back(name, ListImages(root / "images" / name));
  }
  return cameras;
}

// Bundle-adjusts the rig, writes results/rig.yaml and compares it with
// ground_truth/rig.yaml, as `hoikit calibrate --images` and `hoikit compare --rig
// --truth` do; every camera must have a pose.
inline CompareSummary CalibrateAndCompareRig(const std::filesystem::path& root,
                                             const CalibrateSummary& calibration,
                                             const CalibrationBoard& board) {
  const BoardRigStageResult rig = CalibrateRigFromBoard(calibration, board, {});
  EXPECT_TRUE(rig.ok) << rig.failure;
  EXPECT_TRUE(rig.rig.unconnected.empty());
  WriteBoardRigYaml(root / "results" / "rig.yaml", calibration, rig);
  const CompareSummary compare =
      CompareRigFiles(root / "results" / "rig.yaml", root / "ground_truth" / "rig.yaml");
  EXPECT_EQ(compare.cameras.size(), static_cast<std::size_t>(kBoardRigCameras));
  for (const CameraComparison& c : compare.cameras) EXPECT_TRUE(c.has_pose) << c.name;
  return compare;
}

}  // namespace hoikit::testing
