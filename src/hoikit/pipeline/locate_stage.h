// The locate stage (`hoikit locate SESSION`): ArUco markers in every capture image ->
// cam_from_box of every camera, written with the intrinsics to results/rig.yaml
// (seed 004 §5.2.1 and Table 6.2).
//
// Reads results/intrinsics/<camera>.yaml (from the calibrate stage), markers/box.csv
// and capture/step_NNN/<camera>.png. Markers of the object and fingertip maps are set
// aside (they move); any other id the box map lacks is ignored and counted. A camera
// without intrinsics or without enough markers fails alone; the others are written.
// Detected marker corners go to results/capture/step_NNN/<camera>.csv, the residuals
// per camera and box marker to results/marker_residuals.csv. A capture image
// that is missing, empty, not decodable or of another size than the camera's
// intrinsics is skipped with a warning (pipeline/capture_images.h); a camera with no
// usable image fails; a session without any capture image is Error(kBadInput).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/calib/extrinsics.h"
#include "hoikit/detect/aruco_detection.h"

namespace hoikit {

struct LocateOptions {
  ExtrinsicsOptions extrinsics;
  ArucoDetectionOptions aruco;  // `dictionary` is replaced by the session's

  void Check() const;
};

struct CameraLocateResult {
  std::string name;
  bool ok = false;
  std::string failure;                  // when !ok
  CameraExtrinsics extrinsics;          // valid when ok
  // Capture images not used (missing, empty, not decodable or of another size than
  // the intrinsics; the reasons are in LocateSummary::warnings).
  std::vector<std::string> unreadable;
  int other_body_detections = 0;        // markers of the object / fingertips, set aside
};

struct LocateSummary {
  std::vector<CameraLocateResult> cameras;  // session order
  std::filesystem::path output;             // results/rig.yaml, empty when none written
  // results/marker_residuals.csv (io/calibration/marker_residuals_csv.h): each located
  // camera's residuals per box marker; written with the rig, empty when none is.
  std::filesystem::path marker_residuals;
  // For stderr: the skipped capture images with their reasons, and capture images
  // whose size differs from session.yaml's (pipeline/capture_images.h).
  std::vector<std::string> warnings;
  double detect_s = 0.0;
  double solve_s = 0.0;
  double seconds = 0.0;
  int NumFailed() const;
  // One paragraph: cameras located, markers used, the range of the mean reprojection
  // error, the cameras that failed and why, the rig and residuals written, the wall
  // time.
  std::string BriefReport() const;
};

LocateSummary LocateSession(const std::filesystem::path& session,
                            const LocateOptions& options);

}  // namespace hoikit
