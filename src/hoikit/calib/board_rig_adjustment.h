// One joint adjustment of the shared-board rig (board_rig.h) on the moments not left
// out: the placement by breadth-first growth from the reference, the bundle adjustment,
// and how well each shared moment's views fit it. Internal to calib; board_rig.cc
// repeats it while it leaves disagreeing moments out.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "hoikit/calib/board_rig.h"

namespace hoikit {

// One view of a shared moment (seen by two or more connected cameras) after the
// adjustment.
struct RigViewFit {
  std::size_t camera = 0;
  std::string moment;
  double rms_px = 0.0;  // reprojection RMS of the view's corners in the rig, pixels
  // The moment's anchor: the first connected camera (input order) seeing it. For the
  // anchor's own view, anchor == camera and the pose differences are 0.
  std::size_t anchor = 0;
  // camera_from_anchor as this moment's two board poses (each camera calibrated
  // alone) give it, against the rig's: rotation angle (radians) and distance of the
  // translations (metres).
  double rotation_rad = 0.0;
  double translation_m = 0.0;
};

struct RigAdjustment {
  BoardRigSummary summary;        // cameras, unconnected, num_moments, stats, converged
  std::vector<RigViewFit> views;  // every view of a shared moment
};

// Throws as CalibrateBoardRig (board_rig.h). Views named in `left_out` are ignored.
RigAdjustment AdjustBoardRig(const std::vector<BoardRigCamera>& cameras,
                             const CalibrationBoard& board, const BoardRigOptions& options,
                             const std::set<std::string>& left_out);

}  // namespace hoikit
