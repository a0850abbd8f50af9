// `hoikit calibrate --images NAME=DIR ... --board ... --out FILE.yaml`: the calibrate
// stage on plain image folders, one per camera.
//
// One camera: its intrinsics go to FILE.yaml (io/calibration/intrinsics_yaml.h) when it
// calibrates. Several cameras: the shared-board extrinsics (board_rig_stage.h) of the
// cameras that calibrated, written with their intrinsics as one rig YAML to FILE.yaml
// (frame "ref", the first calibrated camera being the reference). When no rig can be
// estimated, or the rig is rejected because the cameras' views of a moment do not
// show one board pose (calib/board_rig.h: mis-paired or unsynchronised views), the
// intrinsics of every camera that calibrated go next to FILE.yaml as
// FILE_<camera>.yaml instead, so they are not lost, and no rig is written.
//
// Which intrinsics: with a rig, the joint ones. The rig's adjustment refines every
// camera's intrinsics together with the extrinsics, and the extrinsics are only
// consistent with those values, so they are what the rig file holds, with the
// statistics of the joint adjustment, and what the summary's `calibration` holds
// (each camera's own calibration, which initialised the rig, is kept in
// CameraCalibrationResult::alone). Without a rig, each camera's own.
//
// FILE must be named .yaml or .yml (the files are OpenCV YAML): another extension is
// Error(kUsage) before any image is read.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hoikit/calib/board_rig.h"
#include "hoikit/io/calibration/rig_formats.h"
#include "hoikit/markers/calibration_board.h"
#include "hoikit/pipeline/board_rig_stage.h"
#include "hoikit/pipeline/calibrate_stage.h"

namespace hoikit {

struct CalibrateImagesOptions {
  CalibrateOptions calibrate;
  BoardRigOptions board_rig;  // with several cameras
  // With several cameras: the rig also in another tool's format
  // (io/calibration/rig_formats.h), beside FILE.yaml as FormatSidecar names it.
  std::optional<RigFormat> also_as;

  void Check() const;
};

// A camera's name and its folder of board images (calibrate_stage.h, ListImages).
using CameraFolder = std::pair<std::string, std::filesystem::path>;

struct CalibrateImagesSummary {
  CalibrateSummary calibration;  // one result per folder, in the order given
  std::filesystem::path out;     // FILE.yaml
  // With several cameras: the shared-board rig (board_rig.ok false: none estimated).
  bool has_board_rig = false;
  BoardRigStageResult board_rig;
  // The files written: FILE.yaml, or without a rig FILE_<camera>.yaml per camera.
  std::vector<CameraFolder> intrinsics_written;  // camera -> file, when no rig
  bool wrote_out = false;                        // FILE.yaml was written
  std::filesystem::path also_written;            // the rig in options.also_as, if any

  // Every camera calibrated and, with several, every one is in the rig.
  bool Complete() const;
  // One paragraph: cameras calibrated, the rig (or why there is none), what was
  // written, the wall time.
  std::string BriefReport() const;
};

// Where the rig in `format` goes beside FILE.yaml: FILE_camchain.yaml (kalibr),
// FILE.toml (anipose), FILE_calibrated_cameras_data.yml (mccalib), FILE_stereo.yml
// (opencv), the folder FILE_colmap (colmap).
std::filesystem::path FormatSidecar(const std::filesystem::path& out, RigFormat format);

// Error(kUsage) unless `out` ends in .yaml or .yml (any case).
void CheckCalibrationOutPath(const std::filesystem::path& out);

// Throws Error(kIo) when a folder does not exist or a file cannot be written; a
// camera that cannot be calibrated fails alone (see the summary).
CalibrateImagesSummary CalibrateImageFolders(const std::vector<CameraFolder>& folders,
                                             const CalibrationBoard& board,
                                             const std::filesystem::path& out,
                                             const CalibrateImagesOptions& options);

}  // namespace hoikit
