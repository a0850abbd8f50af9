// Shared-board extrinsics for `hoikit calibrate --images` with several cameras:
// image files with the same name in two cameras' folders are the same moment, or,
// when no name is shared, files with the same number in their names
// (image_pairing.h: left01.jpg and right01.jpg).
// Runs calib/board_rig.h on the calibrate stage's detections and intrinsics and
// writes one rig YAML (frame "ref", the first camera named being the reference).
#pragma once

#include <filesystem>
#include <string>

#include "hoikit/calib/board_rig.h"
#include "hoikit/pipeline/calibrate_stage.h"
#include "hoikit/pipeline/image_pairing.h"

namespace hoikit {

struct BoardRigStageResult {
  bool ok = false;
  std::string failure;  // why no rig was estimated (when !ok)
  MomentMatch moments_matched_by = MomentMatch::kNone;  // how views were paired
  BoardRigSummary rig;

  // One paragraph: cameras posed relative to the reference, board poses, the
  // reprojection RMS, how views were paired, the cameras left out; or why there is no
  // rig.
  std::string BriefReport() const;
};

// Uses the cameras that calibrated; the first of them is the reference.
BoardRigStageResult CalibrateRigFromBoard(const CalibrateSummary& calibration,
                                          const CalibrationBoard& board,
                                          const BoardRigOptions& options);

// Writes the connected cameras (refined intrinsics, cam_from_ref, their calibration
// statistics) to `path` atomically.
void WriteBoardRigYaml(const std::filesystem::path& path,
                       const CalibrateSummary& calibration,
                       const BoardRigStageResult& rig);

}  // namespace hoikit
