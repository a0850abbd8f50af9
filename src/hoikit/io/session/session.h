// A capture session on disk: where every file lives (SessionLayout) and what the
// session is (SessionSpec, stored in session.yaml). Shared by `hoikit simulate`, which
// writes sessions, and by calibrate / locate / track, which read them and write
// results/. docs/formats.md describes the layout and every file.
//
//   SESSION/
//     session.yaml                         SessionSpec
//     markers/box.csv  object.csv  fingertips.csv        marker maps
//     calib/<camera>/NNN.png                board views (any CalibrationBoard)
//     capture/step_NNN/<camera>.png         one image per step and camera
//     capture/forces.csv                    fingertip forces per step
//     object.yaml                           the modular object's configuration
//     ground_truth/                         synthetic sessions only (same names as
//     results/)
//       intrinsics/<camera>.yaml  rig.yaml  object_poses.yaml  fingertip_poses.yaml
//       mass_properties.yaml  contact_forces.csv
//       calib/<camera>/NNN.csv              true chessboard corners (index,x,y)
//       calib/<camera>/board_poses.yaml     true cam_from_board per view
//       capture/step_NNN/<camera>.csv       true marker corners (id,corner,x,y)
//     results/
//       intrinsics/<camera>.yaml  rig.yaml  object_poses.yaml  fingertip_poses.yaml
//       contacts.csv  scene.mlp
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "hoikit/markers/calibration_board.h"

namespace hoikit {

// The files that exist both as ground truth and as results, under the same names, so
// that `hoikit compare` reads the pair with one set of paths.
struct SessionFiles {
  std::filesystem::path dir;  // SESSION/ground_truth or SESSION/results

  std::filesystem::path Intrinsics(
      const std::string& camera) const;       // intrinsics/<camera>.yaml
  std::filesystem::path Rig() const;          // rig.yaml
  std::filesystem::path ObjectPoses() const;  // object_poses.yaml (box_from_object)
  std::filesystem::path FingertipPoses()
      const;  // fingertip_poses.yaml (object_from_finger)
  std::filesystem::path MassProperties() const;  // mass_properties.yaml
  std::filesystem::path Contacts() const;        // contacts.csv
};

struct SessionLayout {
  std::filesystem::path root;

  explicit SessionLayout(std::filesystem::path root) : root(std::move(root)) {}

  std::filesystem::path SessionYaml() const;       // session.yaml
  std::filesystem::path MarkersDir() const;        // markers/
  std::filesystem::path BoxMarkers() const;        // markers/box.csv
  std::filesystem::path ObjectMarkers() const;     // markers/object.csv
  std::filesystem::path FingertipMarkers() const;  // markers/fingertips.csv (with `part`)

  std::filesystem::path CalibDir(const std::string& camera) const;  // calib/<camera>/
  std::filesystem::path CalibImage(const std::string& camera,
                                   int view) const;  // .../NNN.png

  std::filesystem::path CaptureDir() const;       // capture/
  std::filesystem::path StepDir(int step) const;  // capture/step_NNN/
  std::filesystem::path CaptureImage(int step, const std::string& camera) const;
  std::filesystem::path Forces() const;  // capture/forces.csv
  // object.yaml: the modular object's shell, cavities and inserts
  // (io/physics/modular_object_yaml.h), what `hoikit mass` reads.
  std::filesystem::path ObjectConfig() const;

  SessionFiles GroundTruth() const;  // ground_truth/
  SessionFiles Results() const;      // results/
  // True image positions of the chessboard corners of one calibration view.
  std::filesystem::path TrueCalibCorners(const std::string& camera, int view) const;
  // True image positions of the visible marker corners of one capture image.
  std::filesystem::path TrueCaptureCorners(int step, const std::string& camera) const;
  // True cam_from_board of every calibration view of `camera` (pose YAML).
  std::filesystem::path TrueBoardPoses(const std::string& camera) const;
  // True contact forces per step and finger (io/physics/contact_forces_csv.h).
  std::filesystem::path TrueContactForces() const;
  std::filesystem::path Scene() const;  // results/scene.mlp

  // The calibration images of `camera` present on disk (*.png, *.jpg, *.jpeg, *.tif,
  // *.tiff, *.bmp, any case), sorted by name; empty when the folder is missing.
  std::vector<std::filesystem::path> ListCalibImages(const std::string& camera) const;
  // The steps whose capture/step_NNN/ folder exists, ascending.
  std::vector<int> ListSteps() const;
};

// "NNN": the number zero-padded to three digits (more when it needs them).
std::string IndexName(int index);
// "step_NNN".
std::string StepName(int step);

// Throws Error(kBadInput) naming `field` when `cameras` is empty, or a name is not a
// plain identifier (a folder name) or appears twice.
void CheckCameraNames(const std::vector<std::string>& cameras, const std::string& field);

// What a session is: stored in session.yaml, which also documents units, frames and
// files for a reader who has only the folder (the writer adds that documentation).
struct SessionSpec {
  std::string description;  // free text
  std::string source;       // who made it, e.g. "hoikit simulate box --seed 1"
  bool synthetic = false;   // true when ground_truth/ holds the exact answer

  std::vector<std::string> cameras;  // names; the folders under calib/ and capture/
  int image_width = 0;               // pixels, every camera
  int image_height = 0;

  std::string aruco_dictionary = "DICT_4X4_250";  // an OpenCV predefined dictionary name
  double marker_side_m = 0.0;  // box marker side, metres (the maps hold every corner)

  // The calibration board, any kind. session.yaml's `board` map: `spec` as --board
  // takes it (chessboard:..., charuco:..., aprilgrid:...; docs/boards.md), or for a
  // chessboard `cols`, `rows`, `square_m` (inner corners, metres) without a spec;
  // `type` (chessboard | charuco | aprilgrid) is optional and must match the spec.
  CalibrationBoard board;
  int calib_views = 0;  // board views per camera under calib/<camera>/

  int num_steps = 0;  // rotation steps captured, 0 .. num_steps-1
  double step_rotation_rad =
      0.0;  // gripper rotation between steps, about its pronation axis
  std::vector<std::string> fingertips;  // part names of markers/fingertips.csv

  // Throws Error(kBadInput) naming the field: empty or repeated camera name, camera
  // name that is not a plain identifier, non-positive size, steps or marker side, a
  // non-finite value, an invalid board.
  void Check() const;
};

// Writes session.yaml atomically (with the documentation keys `units`, `frames`,
// `files`). Asserts spec.Check() passes.
void WriteSessionSpec(const std::filesystem::path& path, const SessionSpec& spec);
// Reads and checks session.yaml. Errors name the file and key (with the key's line
// when it is found in the text). Unknown keys are ignored.
SessionSpec ReadSessionSpec(const std::filesystem::path& path);

}  // namespace hoikit
