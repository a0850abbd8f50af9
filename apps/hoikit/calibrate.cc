// hoikit calibrate: camera intrinsics from chessboard views (issue 3 §1).
//   hoikit calibrate SESSION
//   hoikit calibrate --images NAME=DIR [--images NAME=DIR ...] --board
//       chessboard:COLSxROWS:SQUARE_M --out FILE.yaml
#include <cstdio>

#include "calib_report.h"
#include "commands.h"
#include "common.h"
#include "hoikit/core/error.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/pipeline/board_rig_stage.h"
#include "hoikit/detect/chessboard_detection.h"

namespace hoikit::cli {
namespace {

// Writes FILE.yaml: one camera's intrinsics, or with several cameras the rig of the
// shared-board mode (issue 3 §3). Returns the exit code.
int WriteFolders(const CalibrateSummary& summary, const Chessboard& board,
                 const std::filesystem::path& out, nlohmann::json* json, bool print) {
  const int code = summary.NumFailed() > 0 ? 3 : 0;
  if (summary.cameras.size() == 1) {
    const CameraCalibrationResult& c = summary.cameras[0];
    if (c.ok) {
      const CalibrationStats stats = ToCalibrationStats(c);
      WriteIntrinsicsYaml(out, c.intrinsics.camera, &stats);
    }
    return code;
  }
  const BoardRigStageResult rig = CalibrateRigFromBoard(summary, board, {});
  if (!rig.ok) {
    // No rig, but the cameras that calibrated are not lost: each one's intrinsics go
    // next to FILE.yaml as FILE_<camera>.yaml.
    std::fprintf(stderr, "hoikit calibrate: no shared-board extrinsics: %s\n",
                 rig.failure.c_str());
    for (const CameraCalibrationResult& c : summary.cameras) {
      if (!c.ok) continue;
      const std::filesystem::path path =
          out.parent_path() /
          (out.stem().string() + "_" + c.name + out.extension().string());
      const CalibrationStats stats = ToCalibrationStats(c);
      WriteIntrinsicsYaml(path, c.intrinsics.camera, &stats);
      std::fprintf(stderr, "hoikit calibrate: wrote the intrinsics of %s to %s\n",
                   c.name.c_str(), path.c_str());
    }
    return 3;
  }
  WriteBoardRigYaml(out, summary, rig);
  (*json)["extrinsics"] = BoardRigJson(rig.rig);
  (*json)["moments_matched_by"] = MomentMatchName(rig.moments_matched_by);
  if (rig.moments_matched_by == MomentMatch::kNumberInName) {
    std::fprintf(stderr,
                 "hoikit calibrate: no file name is shared between the cameras' folders; "
                 "views are paired by the number in their names (left01.jpg = "
                 "right01.jpg)\n");
  }
  if (print) PrintBoardRig(rig.rig, stdout);
  for (const std::string& name : rig.rig.unconnected) {
    std::fprintf(stderr,
                 "hoikit calibrate: camera %s never sees the board together with another "
                 "camera; left out of %s\n",
                 name.c_str(), out.c_str());
  }
  return rig.rig.unconnected.empty() ? code : 3;
}

}  // namespace

int RunCalibrate(int argc, char** argv) {
  CLI::App app("Calibrate camera intrinsics from chessboard views", "hoikit calibrate");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  std::string session;
  std::vector<std::string> images, models;
  std::string board_text, out;
  std::string detector(ToString(ChessboardDetectionOptions().detector));
  bool json = false;
  app.add_option("session", session, "Session folder (calib/<camera>/ and session.yaml)");
  app.add_option("--images", images, "NAME=DIR: a camera's folder of board images")
      ->take_all();
  app.add_option("--board", board_text,
                 "chessboard:COLSxROWS:SQUARE_M (inner corners, m)");
  app.add_option("--out", out, "Output YAML (with --images)");
  app.add_option("--model", models,
                 "Distortion model: opencv (default), opencv_rational, fisheye; or "
                 "CAMERA=MODEL for one camera");
  app.add_option("--detector", detector,
                 "Chessboard detector: sb (default; findChessboardCornersSB, the most "
                 "boards found, gives up in well under a second), classic "
                 "(findChessboardCorners: fastest on clean views, seconds per view "
                 "without a whole board), auto (classic when a quick check sees a "
                 "board, else sb). Corners are refined with cornerSubPix either way")
      ->check(CLI::IsMember({"sb", "classic", "auto"}));
  app.add_flag("--json", json, "Print a JSON summary on stdout");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    CalibrateOptions options;
    ParseModelOptions(models, &options);
    ParseChessboardDetector(detector, &options.detection.detector);
    if (session.empty() == images.empty()) {
      ThrowUsage("give either SESSION or --images NAME=DIR (not both)",
                 "hoikit calibrate --help");
    }
    CalibrateSummary summary;
    nlohmann::json extra = nlohmann::json::object();
    int code = 0;
    if (!session.empty()) {
      summary = CalibrateSession(session, options);
      code = summary.NumFailed() > 0 ? 3 : 0;
      if (!json) PrintCalibrate(summary, stdout);
    } else {
      if (board_text.empty() || out.empty()) {
        ThrowUsage("--images needs --board and --out",
                   "e.g. --board chessboard:9x6:0.025 --out left.yaml");
      }
      const Chessboard board = Chessboard::Parse(board_text);
      std::vector<std::pair<std::string, std::vector<std::filesystem::path>>> cameras;
      for (const std::string& item : images) {
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
          ThrowUsage("--images " + item + ": expected NAME=DIR");
        }
        cameras.emplace_back(item.substr(0, eq), ListImages(item.substr(eq + 1)));
      }
      summary = CalibrateCameras(cameras, board, options);
      if (!json) PrintCalibrate(summary, stdout);
      code = WriteFolders(summary, board, out, &extra, !json);
    }
    if (json) {
      nlohmann::json doc = CalibrateJson(summary);
      doc.update(extra);
      std::printf("%s\n", doc.dump(2).c_str());
    }
    for (const CameraCalibrationResult& c : summary.cameras) {
      if (!c.ok) {
        std::fprintf(stderr, "hoikit calibrate: camera %s: %s%s\n", c.name.c_str(),
                     c.failure.c_str(),
                     c.hint.empty() ? "" : (" (hint: " + c.hint + ")").c_str());
      }
    }
    return code;
  });
}

}  // namespace hoikit::cli
