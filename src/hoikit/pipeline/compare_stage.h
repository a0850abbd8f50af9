// `hoikit compare SESSION` for synthetic sessions: results/ against ground_truth/
// (issue 3 §4). Per camera: intrinsics errors (camera_error.h), the pose error of
// cam_from_box, the reprojection figures the stages reported, and how far the
// detected corners are from the true ones (the detector's own error, the floor any
// calibration RMS can reach).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/calib/camera_error.h"

namespace hoikit {

struct CameraComparison {
  std::string name;
  bool has_intrinsics = false;  // results/intrinsics/<camera>.yaml present
  bool has_pose = false;        // camera present in results/rig.yaml
  IntrinsicsError intrinsics;
  PoseError pose;
  double calib_rms_px = 0.0;           // calibration RMS the calibrate stage reported
  double locate_reproj_mean_px = 0.0;  // mean reprojection error of locate (Table 6.2)
  // RMS distance (pixels) between detected and true corners, over the matched
  // corners of results/calib/ and results/capture/; -1 when nothing matched.
  double calib_detect_rms_px = -1.0;
  int calib_detect_count = 0;
  double marker_detect_rms_px = -1.0;
  int marker_detect_count = 0;
};

struct CompareSummary {
  std::vector<CameraComparison> cameras;  // session order
};

// Throws Error(kBadInput) when the session has no ground truth.
CompareSummary CompareSession(const std::filesystem::path& session);

}  // namespace hoikit
