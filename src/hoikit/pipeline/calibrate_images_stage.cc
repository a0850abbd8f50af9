#include "hoikit/pipeline/calibrate_images_stage.h"

#include <fmt/format.h>

#include "hoikit/io/calibration/intrinsics_yaml.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

void WriteIntrinsics(const fs::path& path, const CameraCalibrationResult& c) {
  const CalibrationStats stats = ToCalibrationStats(c);
  WriteIntrinsicsYaml(path, c.intrinsics.camera, &stats);
}

}  // namespace

void CalibrateImagesOptions::Check() const {
  calibrate.Check();
  board_rig.Check();
}

bool CalibrateImagesSummary::Complete() const {
  if (calibration.NumFailed() > 0) return false;
  return !has_board_rig || (board_rig.ok && board_rig.rig.unconnected.empty());
}

std::string CalibrateImagesSummary::BriefReport() const {
  std::string report = calibration.BriefReport();
  if (has_board_rig) report += " " + board_rig.BriefReport();
  if (wrote_out) report += fmt::format(" Wrote {}.", out.string());
  for (const auto& [camera, path] : intrinsics_written) {
    report += fmt::format(" Wrote the intrinsics of {} to {}.", camera, path.string());
  }
  return report;
}

CalibrateImagesSummary CalibrateImageFolders(const std::vector<CameraFolder>& folders,
                                             const Chessboard& board, const fs::path& out,
                                             const CalibrateImagesOptions& options) {
  options.Check();
  std::vector<std::pair<std::string, std::vector<fs::path>>> cameras;
  for (const auto& [name, dir] : folders) cameras.emplace_back(name, ListImages(dir));
  CalibrateImagesSummary summary;
  summary.out = out;
  summary.calibration = CalibrateCameras(cameras, board, options.calibrate);
  if (summary.calibration.cameras.size() == 1) {
    const CameraCalibrationResult& c = summary.calibration.cameras[0];
    if (c.ok) {
      WriteIntrinsics(out, c);
      summary.wrote_out = true;
    }
    return summary;
  }
  summary.has_board_rig = true;
  summary.board_rig =
      CalibrateRigFromBoard(summary.calibration, board, options.board_rig);
  if (!summary.board_rig.ok) {
    // No rig, but the cameras that calibrated are not lost: FILE_<camera>.yaml each.
    for (const CameraCalibrationResult& c : summary.calibration.cameras) {
      if (!c.ok) continue;
      const fs::path path = out.parent_path() / (out.stem().string() + "_" + c.name +
                                                 out.extension().string());
      WriteIntrinsics(path, c);
      summary.intrinsics_written.emplace_back(c.name, path);
    }
    return summary;
  }
  WriteBoardRigYaml(out, summary.calibration, summary.board_rig);
  summary.wrote_out = true;
  return summary;
}

}  // namespace hoikit
