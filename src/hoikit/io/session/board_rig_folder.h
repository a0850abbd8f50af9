// A shared-board rig calibration folder on disk, as `hoikit simulate board-rig` writes
// it and a user's synchronised rig records a board sequence: where every file lives
// (BoardRigFolder) and what the folder holds (BoardRigDescription, board_rig.yaml).
// docs/sim_board_rig.md describes the world.
//
//   DIR/
//     board_rig.yaml                        BoardRigDescription
//     images/<camera>/NNN.png               moment NNN seen by <camera> (every camera
//                                           captures every moment)
//     ground_truth/rig.yaml                 intrinsics and cam_from_ref per camera
//                                           (frame "ref": the first camera; rig YAML)
//     ground_truth/intrinsics/<camera>.yaml
//     ground_truth/board_poses.yaml         ref_from_board per moment (pose YAML)
//     ground_truth/calib/<camera>/NNN.csv   true pixel of every visible board corner
//                                           (index,x,y; io/calibration/corners_csv.h),
//                                           absent when none is visible
//     ground_truth/visibility.csv           per moment and camera
//                                           (io/calibration/board_visibility_csv.h)
//
// board_rig.yaml (OpenCV FileStorage YAML; readers ignore unknown keys):
//
//   description: "Cameras on an arc converging on a working volume, ..."
//   source: "hoikit simulate board-rig --seed 1 ..."
//   seed: "1"                      as text: FileStorage integers are 32-bit
//   board: "chessboard:9x6:0.03"   as --board takes it
//   board_margin_m: 2.0e-02        white border around the squares, metres
//   camera_names: [ cam0, cam1 ]
//   image_width: 1920
//   image_height: 1080
//   moments: 48
//   calibrate_command: "hoikit calibrate --images cam0=DIR/images/cam0 ..."
//   compare_command: "hoikit compare --rig DIR/results/rig.yaml --truth ..."
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "hoikit/markers/calibration_board.h"

namespace hoikit {

struct BoardRigFolder {
  std::filesystem::path root;

  explicit BoardRigFolder(std::filesystem::path root) : root(std::move(root)) {}

  std::filesystem::path Description() const;                         // board_rig.yaml
  std::filesystem::path ImagesDir(const std::string& camera) const;  // images/<camera>/
  std::filesystem::path Image(const std::string& camera, int moment) const;  // NNN.png
  std::filesystem::path GroundTruthDir() const;  // ground_truth/
  std::filesystem::path TrueRig() const;         // ground_truth/rig.yaml
  std::filesystem::path TrueIntrinsics(const std::string& camera) const;
  std::filesystem::path TrueBoardPoses() const;  // ground_truth/board_poses.yaml
  std::filesystem::path TrueCorners(const std::string& camera, int moment) const;
  std::filesystem::path Visibility() const;  // ground_truth/visibility.csv
};

struct BoardRigDescription {
  std::string source;  // who made it, e.g. the command line
  std::uint64_t seed = 0;
  CalibrationBoard board;  // any kind (markers/calibration_board.h)
  double board_margin_m = 0.0;
  std::vector<std::string> cameras;  // the folders under images/
  int image_width = 0;               // pixels, every camera
  int image_height = 0;
  int moments = 0;  // images per camera

  // Throws Error(kBadInput) naming the field: no camera, a camera name that is not a
  // plain identifier or is repeated, a non-positive size or count, an invalid board.
  void Check() const;
};

// Writes board_rig.yaml atomically, with the calibrate and compare commands for the
// folder. Throws what description.Check() throws.
void WriteBoardRigDescription(const std::filesystem::path& path,
                              const BoardRigDescription& description);
// Reads and checks board_rig.yaml. Errors name the file and key.
BoardRigDescription ReadBoardRigDescription(const std::filesystem::path& path);

}  // namespace hoikit
