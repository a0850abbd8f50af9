// `hoikit compare SESSION` for synthetic sessions: results/ against ground_truth/.
// Per camera: intrinsics errors (camera_error.h), the pose error of
// cam_from_box, the reprojection figures the stages reported, and how far the
// detected corners are from the true ones (the detector's own error, the floor any
// calibration RMS can reach).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/calib/camera_error.h"
#include "hoikit/pipeline/track_compare.h"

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
  // Empty when the poses are compared in the rig frame (cam_from_box); otherwise the
  // camera both rigs were re-expressed relative to (cam_from_<reference>).
  std::string reference;
  // Cameras of the estimate the ground truth lacks (not compared).
  std::vector<std::string> unknown_cameras;
  // The track stage's results against the truth (CompareSession; has_results false
  // when the session has not been tracked, and for rig files).
  TrackComparison tracking;

  // One paragraph: cameras compared, the largest intrinsics and pose errors, and the
  // tracking's when there is one.
  std::string BriefReport() const;
};

// The calibration RMS over the detector's own corner error (detected against true
// corners): about 1 at the noise floor. NaN when either is unknown.
double CalibRmsRatio(const CameraComparison& c);

// Throws Error(kBadInput) when the session has no ground truth, has no results at all
// (naming the files and the commands that make them), or has been tracked but has no
// true poses (track_compare.h).
CompareSummary CompareSession(const std::filesystem::path& session);

// `hoikit compare --rig EST.yaml --truth GT.yaml`: a rig YAML (io/rig_yaml.h), e.g. of
// the shared-board mode of `hoikit calibrate --images`, against the true rig, per
// camera of the truth (in its order). When both files use the same rig frame and it
// is not "ref", the poses cam_from_<frame> are compared as they are. Otherwise (a
// board rig's frame is its first camera, which the user chose) both rigs are first
// re-expressed relative to the estimate's first camera: cam_from_first =
// cam_from_rig * (first_from_rig)^-1, so the reference camera's error is zero and
// the others' errors are those of the relative poses. calib_rms_px and
// locate_reproj_mean_px come from the estimate's statistics (calibration and
// cam_from_<frame> reprojection). Throws Error(kBadInput) when the estimate's first
// camera is not in the truth, or no camera is shared.
CompareSummary CompareRigFiles(const std::filesystem::path& estimate,
                               const std::filesystem::path& truth);

// What `hoikit compare` compares: a session, or a rig file and the true one.
struct CompareOptions {
  // A synthetic session (hoikit simulate box), or a folder of hoikit simulate
  // board-rig (its board_rig.yaml present): then its results/rig.yaml against its
  // ground_truth/rig.yaml, as CompareRigFiles.
  std::filesystem::path session;
  std::filesystem::path rig;    // a rig YAML to compare, instead of a session
  std::filesystem::path truth;  // the true rig for `rig`

  // Error(kUsage) unless either `session` or both `rig` and `truth` are given.
  void Check() const;
};

// `hoikit compare`: CompareSession or CompareRigFiles, as `options` say (a board-rig
// folder without results/rig.yaml is Error(kBadInput) naming its calibrate_command).
CompareSummary CompareResults(const CompareOptions& options);

}  // namespace hoikit
