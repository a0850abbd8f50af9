// hoikit calibrate: camera intrinsics (and a rig) from views of a calibration board.
//   hoikit calibrate SESSION
//   hoikit calibrate --images NAME=DIR [--images NAME=DIR ...] --board SPEC
//       --out FILE.yaml   (SPEC: chessboard:..., charuco:... or aprilgrid:...)
// Several --images folders give a shared-board rig (pipeline/calibrate_images_stage.h),
// written only when every moment's views agree (calib/board_rig.h).
#include <cstdio>

#include "command.h"
#include "common.h"
#include "option_checks.h"
#include "option_names.h"
#include "hoikit/core/error.h"
#include "hoikit/detect/board_detection.h"
#include "hoikit/pipeline/calibrate_images_stage.h"
#include "hoikit/report/calibrate_report.h"

namespace hoikit::cli {
namespace {

// Parses repeated --model values: "fisheye" (every camera) or "left=fisheye".
// Throws Error(kUsage) on an unknown model name.
void ParseModelOptions(const std::vector<std::string>& values,
                       CalibrateOptions* options) {
  for (const std::string& value : values) {
    const auto eq = value.find('=');
    const std::string model_name = eq == std::string::npos ? value : value.substr(eq + 1);
    CameraModel model;
    if (!ParseCameraModel(model_name, &model)) {
      ThrowUsage("--model " + value + ": unknown camera model '" + model_name + "'",
                 "use opencv, opencv_rational or fisheye, optionally as CAMERA=MODEL");
    }
    if (eq == std::string::npos) {
      options->intrinsics.model = model;
    } else {
      options->model_by_camera[value.substr(0, eq)] = model;
    }
  }
}

// The --images values, NAME=DIR each.
std::vector<CameraFolder> ParseImageFolders(const std::vector<std::string>& values) {
  std::vector<CameraFolder> folders;
  for (const std::string& item : values) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
      ThrowUsage("--images " + item + ": expected NAME=DIR");
    }
    folders.emplace_back(item.substr(0, eq), item.substr(eq + 1));
  }
  return folders;
}

}  // namespace

int RunCalibrate(int argc, char** argv) {
  CLI::App app("Calibrate camera intrinsics from views of a chessboard, ChArUco board or AprilGrid",
               "hoikit calibrate");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  std::string session;
  std::vector<std::string> images, models;
  std::string board_text, out;
  std::string detector(ToString(ChessboardDetectionOptions().detector));
  BoardRigOptions rig_options;
  int min_corners = BoardDetectionOptions().min_corners;
  std::string format;
  bool json = false;
  app.add_option("session", session, "Session folder (calib/<camera>/ and session.yaml)");
  app.add_option("--images", images, "NAME=DIR: a camera's folder of board images")
      ->take_all();
  app.add_option("--board", board_text,
                 "The board (sizes in metres): chessboard:COLSxROWS:SQUARE_M (inner "
                 "corners), charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT[:legacy] (squares; "
                 "OpenCV's layout, :legacy for boards printed before OpenCV 4.6 with even "
                 "rows), aprilgrid:COLSxROWS:TAG_M:SPACING (Kalibr's tag36h11 grid; "
                 "SPACING = gap / tag side). docs/boards.md");
  app.add_option("--min-corners", min_corners,
                 "ChArUco and AprilGrid: a view is used when at least this many corners "
                 "are found (partial views welcome). Default 8")
      ->check(CLI::Range(4, 100000));
  app.add_option("--out", out,
                 "Output file (with --images), OpenCV YAML: the name must end in .yaml or "
                 ".yml. Several cameras: the rig; FILE_<camera>.yaml each when no rig");
  SetsField(app.add_option("--model", models,
                           "Distortion model: opencv (default), opencv_rational, "
                           "fisheye; or CAMERA=MODEL for one camera"),
            "CalibrateOptions::model_by_camera");
  app.add_option("--detector", detector,
                 "Chessboard detector: auto (default: per image findChessboardCorners "
                 "with one global threshold, ~10 ms whether or not it finds the board, "
                 "then findChessboardCornersSB where it finds none; a camera switches "
                 "to sb alone after classic missed " +
                     std::to_string(ChessboardChoiceOptions().max_classic_misses) +
                     " boards that sb found; where both find a board the refined "
                     "corners are the same), sb (findChessboardCornersSB "
                 "only: the most boards, 0.1-0.6 s per image), classic "
                 "(findChessboardCorners with an adaptive threshold only: fast on clean "
                 "views, seconds per view whose board is cut by the border). Corners "
                 "are refined with cornerSubPix either way. docs/calibration.md")
      ->check(CLI::IsMember({"sb", "classic", "auto"}));
  app.add_option("--disagree-factor", rig_options.max_view_rms_factor,
                 "Several cameras: a view disagrees with the others of its moment when it "
                 "fits the rig worse than this many times its camera's RMS alone (and "
                 "--disagree-px); a minority of such moments is left out, more reject "
                 "the rig (exit 3). Default 3 (the per-camera outlier-view rule)")
      ->check(CLI::Range(1.0, 1e6));
  app.add_option("--disagree-px", rig_options.min_disagreement_px,
                 "Several cameras: the least RMS, pixels, of a view that disagrees, "
                 "whatever --disagree-factor allows. Default 0.5 px")
      ->check(AtLeast(0));
  app.add_option("--format", format,
                 "Several cameras: also write the rig for another tool beside --out: "
                 "kalibr (FILE_camchain.yaml), anipose (FILE.toml), mccalib "
                 "(FILE_calibrated_cameras_data.yml), opencv (FILE_stereo.yml, two "
                 "cameras), colmap (folder FILE_colmap); docs/formats.md")
      ->check(CLI::IsMember({"hoikit", "kalibr", "anipose", "mccalib", "opencv", "colmap"}));
  app.add_flag("--json", json, "Print a JSON summary on stdout");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    CalibrateImagesOptions options;
    options.board_rig = rig_options;
    ParseModelOptions(models, &options.calibrate);
    ParseChessboardDetector(detector, &options.calibrate.detection.chessboard.detector);
    options.calibrate.detection.min_corners = min_corners;
    if (!format.empty()) {
      RigFormat rig_format;
      ParseRigFormat(format, &rig_format);
      options.also_as = rig_format;
    }
    if (session.empty() == images.empty()) {
      ThrowUsage("give either SESSION or --images NAME=DIR (not both)",
                 "hoikit calibrate --help");
    }
    if (!session.empty()) {
      const CalibrateSummary summary = CalibrateSession(session, options.calibrate);
      PrintCalibrateReport(summary, json, stdout, stderr);
      return summary.NumFailed() > 0 ? 3 : 0;
    }
    if (board_text.empty() || out.empty()) {
      ThrowUsage("--images needs --board and --out",
                 "e.g. --board chessboard:9x6:0.025 --out left.yaml");
    }
    const CalibrationBoard board = CalibrationBoard::Parse(board_text);
    const CalibrateImagesSummary summary =
        CalibrateImageFolders(ParseImageFolders(images), board, out, options);
    PrintCalibrateImagesReport(summary, json, stdout, stderr);
    return summary.Complete() ? 0 : 3;
  });
}

}  // namespace hoikit::cli
