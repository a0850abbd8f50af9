#include "hoikit/pipeline/board_rig_stage.h"

#include <fmt/format.h>

#include "hoikit/core/error.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/pipeline/image_pairing.h"

namespace hoikit {

std::string BoardRigStageResult::BriefReport() const {
  if (!ok) return "Shared-board rig: none (" + failure + ").";
  int connected = 0;
  for (const BoardRigCameraResult& c : rig.cameras) connected += c.connected;
  std::string report = fmt::format(
      "Shared-board rig: {} of {} cameras posed relative to {} from {} board poses, "
      "reprojection RMS {:.3f} px, views paired by {}",
      connected, rig.cameras.size(), rig.cameras.empty() ? "-" : rig.cameras[0].name,
      rig.num_moments, rig.stats.rms_px, MomentMatchName(moments_matched_by));
  for (std::size_t i = 0; i < rig.unconnected.size(); ++i) {
    report += (i == 0 ? "; left out: " : ", ") + rig.unconnected[i];
  }
  return report + ".";
}

BoardRigStageResult CalibrateRigFromBoard(const CalibrateSummary& calibration,
                                          const CalibrationBoard& board,
                                          const BoardRigOptions& options) {
  BoardRigStageResult result;
  std::vector<const CameraCalibrationResult*> calibrated;
  std::vector<std::vector<std::string>> file_names;
  for (const CameraCalibrationResult& c : calibration.cameras) {
    if (!c.ok) continue;
    calibrated.push_back(&c);
    std::vector<std::string>& names = file_names.emplace_back();
    for (const std::filesystem::path& image : c.images) {
      names.push_back(image.filename().string());
    }
  }
  const MomentNames moments = MatchMoments(file_names);
  result.moments_matched_by = moments.match;
  std::vector<BoardRigCamera> cameras;
  for (std::size_t k = 0; k < calibrated.size(); ++k) {
    const CameraCalibrationResult& c = *calibrated[k];
    BoardRigCamera& camera = cameras.emplace_back();
    camera.name = c.name;
    camera.intrinsics = c.intrinsics;
    // The same views, in the same order, as the calibrate stage gave CalibrateIntrinsics.
    for (std::size_t i = 0; i < c.images.size(); ++i) {
      if (c.corners[i].empty()) continue;
      BoardView& view = camera.views.emplace_back();
      view.name = moments.keys[k][i];
      view.pixels = c.corners[i];
      for (const int id : c.corner_ids[i]) {
        view.points_in_board.push_back(board.CornerInBoard(id));
      }
    }
  }
  if (cameras.size() < 2) {
    result.failure = "fewer than two cameras calibrated";
    return result;
  }
  try {
    result.rig = CalibrateBoardRig(cameras, board, options);
    result.ok = true;
  } catch (const Error& e) {
    result.failure = e.message();
  }
  return result;
}

void WriteBoardRigYaml(const std::filesystem::path& path,
                       const CalibrateSummary& calibration,
                       const BoardRigStageResult& rig) {
  RigFile file;
  file.frame = "ref";
  for (const BoardRigCameraResult& c : rig.rig.cameras) {
    if (!c.connected) continue;
    file.rig.cameras.push_back({c.name, c.camera, c.cam_from_ref});
    for (const CameraCalibrationResult& cal : calibration.cameras) {
      if (cal.name == c.name) file.calibration[c.name] = ToCalibrationStats(cal);
    }
    file.locate[c.name] = ToReprojectionStats(c.stats);
  }
  WriteRigYaml(path, file);
}

}  // namespace hoikit
