#include "hoikit/pipeline/calibrate_images_stage.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>

#include "hoikit/core/error.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/calibration/rig_yaml.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

void WriteIntrinsics(const fs::path& path, const CameraCalibrationResult& c) {
  const CalibrationStats stats = ToCalibrationStats(c);
  WriteIntrinsicsYaml(path, c.intrinsics.camera, &stats, &c.intrinsics.params_covariance);
}

constexpr const char* kLeftOutReason =
    "left out of the rig: the cameras' views of this moment disagree";

// The rig's joint intrinsics become the camera's (`alone` keeps its own calibration),
// with the statistics of the joint adjustment, so that the rig file, the table and the
// JSON show one set (calibrate_images_stage.h).
void UseJointIntrinsics(const BoardRigSummary& rig, const CoverageOptions& coverage,
                        CalibrateSummary* calibration) {
  // The moment keys of the calibrated cameras' images, as board_rig_stage.h paired them.
  std::vector<CameraCalibrationResult*> calibrated;
  std::vector<std::vector<std::string>> file_names;
  for (CameraCalibrationResult& c : calibration->cameras) {
    if (!c.ok) continue;
    calibrated.push_back(&c);
    std::vector<std::string>& names = file_names.emplace_back();
    for (const fs::path& image : c.images) names.push_back(image.filename().string());
  }
  const MomentNames moments = MatchMoments(file_names);
  for (std::size_t k = 0; k < calibrated.size(); ++k) {
    CameraCalibrationResult& c = *calibrated[k];
    const auto joint = std::find_if(rig.cameras.begin(), rig.cameras.end(),
                                    [&](const auto& r) { return r.name == c.name; });
    if (joint == rig.cameras.end() || !joint->connected) continue;
    std::map<std::string, std::string> moment_of_file;
    for (std::size_t i = 0; i < c.images.size(); ++i) {
      moment_of_file[file_names[k][i]] = moments.keys[k][i];
    }
    c.alone = c.intrinsics;
    IntrinsicsSummary& s = c.intrinsics;
    s.camera = joint->camera;
    s.stats = joint->stats;
    s.params_covariance.resize(0, 0);  // the joint adjustment computes none
    s.views_used = 0;
    s.views_rejected = 0;
    std::vector<Eigen::Vector2d> used_corners;
    for (std::size_t i = 0, v = 0; i < c.images.size(); ++i) {
      if (c.corners[i].empty()) continue;
      ViewResult& view = s.views.at(v++);
      const auto fit = joint->views.find(moment_of_file.at(view.name));
      if (view.used && fit == joint->views.end()) {
        view.used = false;
        view.reject_reason = kLeftOutReason;
      } else if (view.used) {
        view.rms_px = fit->second.rms_px;
        view.cam_from_board = fit->second.cam_from_board;
        used_corners.insert(used_corners.end(), c.corners[i].begin(), c.corners[i].end());
      }
      ++(view.used ? s.views_used : s.views_rejected);
    }
    s.coverage = ComputeCoverage(used_corners, s.camera.width, s.camera.height, coverage);
  }
}

}  // namespace

void CalibrateImagesOptions::Check() const {
  calibrate.Check();
  board_rig.Check();
}

fs::path FormatSidecar(const fs::path& out, RigFormat format) {
  const fs::path stem = out.parent_path() / out.stem();
  switch (format) {
    case RigFormat::kKalibr: return stem.string() + "_camchain.yaml";
    case RigFormat::kAnipose: return stem.string() + ".toml";
    case RigFormat::kMcCalib: return stem.string() + "_calibrated_cameras_data.yml";
    case RigFormat::kOpenCv: return stem.string() + "_stereo.yml";
    case RigFormat::kColmap: return stem.string() + "_colmap";
    case RigFormat::kHoikit: break;
  }
  return out;
}

void CheckCalibrationOutPath(const fs::path& out) {
  std::string ext = out.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (ext == ".yaml" || ext == ".yml") return;
  ThrowUsage("--out " + out.string() + ": calibration files are OpenCV YAML; " +
                 (ext.empty() ? "the name has no extension"
                              : "'" + out.extension().string() + "' is not a YAML name"),
             "name the file .yaml or .yml, e.g. --out " +
                 (out.parent_path() / (out.stem().string() + ".yaml")).string());
}

bool CalibrateImagesSummary::Complete() const {
  if (calibration.NumFailed() > 0) return false;
  return !has_board_rig || (board_rig.ok && board_rig.rig.unconnected.empty());
}

std::string CalibrateImagesSummary::BriefReport() const {
  std::string report = calibration.BriefReport();
  if (has_board_rig) report += " " + board_rig.BriefReport();
  const int left_out =
      has_board_rig && board_rig.ok ? board_rig.rig.NumMomentsLeftOut() : 0;
  if (left_out > 0) {
    report +=
        fmt::format(" {} moments left out of the rig: their views disagree.", left_out);
  }
  if (wrote_out) report += fmt::format(" Wrote {}.", out.string());
  if (!also_written.empty()) report += fmt::format(" Wrote {}.", also_written.string());
  for (const auto& [camera, path] : intrinsics_written) {
    report += fmt::format(" Wrote the intrinsics of {} to {}.", camera, path.string());
  }
  return report;
}

CalibrateImagesSummary CalibrateImageFolders(const std::vector<CameraFolder>& folders,
                                             const CalibrationBoard& board, const fs::path& out,
                                             const CalibrateImagesOptions& options) {
  options.Check();
  CheckCalibrationOutPath(out);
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
  if (summary.board_rig.ok && !summary.board_rig.rig.Accepted()) {
    // The views do not show one board pose per moment: the rig is garbage.
    summary.board_rig.ok = false;
    summary.board_rig.failure = summary.board_rig.rig.rejection;
  }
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
  UseJointIntrinsics(summary.board_rig.rig, options.calibrate.intrinsics.coverage,
                     &summary.calibration);
  WriteBoardRigYaml(out, summary.calibration, summary.board_rig);
  summary.wrote_out = true;
  if (options.also_as && *options.also_as != RigFormat::kHoikit) {
    summary.also_written = FormatSidecar(out, *options.also_as);
    WriteRigAs(summary.also_written, ReadRigYaml(out).rig, *options.also_as);
  }
  return summary;
}

}  // namespace hoikit
