// Statistics written next to calibration, location and tracking results (the figures
// of seed 004 Tables 6.1-6.5). Plain values; the algorithms compute them, io/ stores
// them.
#pragma once

#include <string>
#include <vector>

#include "hoikit/core/error_stats.h"

namespace hoikit {

// Summary of a set of reprojection errors, each the image distance (pixels) between a
// detected point and the projection of its model point: the ErrorStats the algorithms
// compute (`count` is the number of corners, written as num_corners), and the number
// of marker observations they come from.
struct ReprojectionStats : ErrorStats {
  int num_markers = 0;  // 0 for chessboards
};

// One calibration view (image) of one camera.
struct CalibrationView {
  std::string name;           // image file name, e.g. "007.png"
  bool used = true;           // false when rejected or the board was not found
  double rms_px = 0.0;        // RMS reprojection error of its corners (0 when not found)
  int num_corners = 0;        // corners detected
  std::string reject_reason;  // why it was not used; empty when used
};

// What calibrating one camera's intrinsics achieved (seed 004 Table 6.1).
struct CalibrationStats {
  ReprojectionStats reprojection;  // over the corners of the views used
  int views_used = 0;
  int views_rejected = 0;              // includes views where the board was not found
  std::vector<CalibrationView> views;  // every view considered, in file order
  double coverage = -1.0;              // fraction of image grid cells reached; -1 unknown
};

}  // namespace hoikit
