// The calibrate stage: board images on disk (any CalibrationBoard kind) -> intrinsics files. Two ways in:
// a session (every camera's calib/<camera>/ images and the board of
// session.yaml, written to results/intrinsics/<camera>.yaml), or plain image folders
// (written to one intrinsics YAML, or a rig YAML for several cameras).
//
// A camera that cannot be calibrated (fewer than 5 usable views, board never found)
// fails alone: the summary says why and the other cameras are still written.
// Unreadable images are named and skipped; views without the board are listed.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hoikit/calib/intrinsics.h"
#include "hoikit/detect/board_detection.h"
#include "hoikit/io/calibration/reprojection_stats.h"
#include "hoikit/markers/calibration_board.h"

namespace hoikit {

struct CalibrateOptions {
  IntrinsicsOptions intrinsics;  // intrinsics.model is the default model
  // Per-camera override; a camera not calibrated here is Error(kUsage).
  std::map<std::string, CameraModel> model_by_camera;
  BoardDetectionOptions detection;  // any board kind (detect/board_detection.h)

  void Check() const;
};

// One camera's images and what became of them.
struct CameraCalibrationResult {
  std::string name;
  bool ok = false;
  std::string failure;                        // why no intrinsics were written (when !ok)
  std::string hint;                           // what to do about it, may be empty
  IntrinsicsSummary intrinsics;               // valid when ok
  // Set when a shared-board rig refined this camera (calibrate_images_stage.h): the
  // camera calibrated alone, which initialised the rig. `intrinsics` then holds the
  // rig's joint values and their statistics, the ones written to the rig file.
  std::optional<IntrinsicsSummary> alone;
  std::vector<std::filesystem::path> images;  // every image considered, sorted
  std::vector<std::string> unreadable;        // "FILE: why", files not decoded
  // "FILE: warning": images decoded with the decoder's complaints (a truncated or
  // corrupt JPEG, io/base/image_file.h), used as they came out.
  std::vector<std::string> decode_warnings;
  std::vector<std::string> board_not_found;   // file names without the board
  // Detected corners per image (empty when not found) and their ids
  // (CalibrationBoard::CornerInBoard's), parallel to `corners`.
  std::vector<std::vector<Eigen::Vector2d>> corners;
  std::vector<std::vector<int>> corner_ids;
  std::filesystem::path output;  // the file written, empty when none
  // Chessboards: the boards each detector found (chessboard_detection.h), and whether
  // kAuto dropped the classic try for this camera (chessboard_detector_choice.h).
  int boards_by_classic = 0;
  int boards_by_sb = 0;
  bool detector_switched = false;
  double detect_s = 0.0;         // wall time of corner detection
  double solve_s = 0.0;          // wall time of the calibration
};

struct CalibrateSummary {
  std::vector<CameraCalibrationResult> cameras;  // in the order given
  double seconds = 0.0;                          // wall time of the whole stage
  // Process CPU time (all threads) of the board detection (decoding included) and of
  // the whole stage, seconds.
  double detect_cpu_s = 0.0;
  double cpu_s = 0.0;
  int NumFailed() const;
  // One paragraph: cameras calibrated, views used and rejected, the range of the
  // reprojection RMS, the cameras that failed and why, the wall time.
  std::string BriefReport() const;
};

// Detects the board in `images` and calibrates; reads files, writes nothing.
// `width`/`height` 0 means "take the size of the first readable image".
CameraCalibrationResult CalibrateCameraImages(
    const std::string& name, const std::vector<std::filesystem::path>& images,
    const CalibrationBoard& board, const CalibrateOptions& options);

// Several cameras, detection parallel over all images. Writes nothing.
CalibrateSummary CalibrateCameras(
    const std::vector<std::pair<std::string, std::vector<std::filesystem::path>>>&
        cameras,
    const CalibrationBoard& board, const CalibrateOptions& options);

// `hoikit calibrate SESSION`: every camera of session.yaml; writes
// results/intrinsics/<camera>.yaml and the detected corners as
// results/calib/<camera>/<image>.csv (the layout of the ground-truth corners).
CalibrateSummary CalibrateSession(const std::filesystem::path& session,
                                  const CalibrateOptions& options);

// The images of a folder (*.png, *.jpg, *.jpeg, *.tif, *.tiff, *.bmp), sorted.
// Error(kIo) when the folder does not exist.
std::vector<std::filesystem::path> ListImages(const std::filesystem::path& dir);

// The statistics io/ writes next to intrinsics.
CalibrationStats ToCalibrationStats(const CameraCalibrationResult& result);

// Per-corner error statistics (calib/) in the form io/ writes (num_markers left 0).
ReprojectionStats ToReprojectionStats(const ErrorStats& stats);

}  // namespace hoikit
