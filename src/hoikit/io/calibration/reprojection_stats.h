// Statistics written next to calibration, location and tracking results (the figures
// of seed 004 Tables 6.1-6.5). Plain values; the algorithms compute them, io/ stores
// them.
#pragma once

#include <string>
#include <vector>

namespace hoikit {

// Summary of a set of reprojection errors, each the image distance (pixels) between a
// detected point and the projection of its model point.
struct ReprojectionStats {
  double rms_px = 0.0;     // sqrt(mean(e^2)), what cv::calibrateCamera returns
  double mean_px = 0.0;    // mean(e)
  double median_px = 0.0;  // median(e)
  double std_px = 0.0;     // population standard deviation of e
  double max_px = 0.0;     // max(e)
  int num_corners = 0;     // number of corners (points) the figures are over
  int num_markers = 0;     // number of marker observations (0 for chessboards)
};

// Summary of `errors_px` (all finite, >= 0). Zeros with num_corners = 0 when empty.
ReprojectionStats ComputeReprojectionStats(std::vector<double> errors_px);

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
