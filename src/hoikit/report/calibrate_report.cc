#include "hoikit/report/calibrate_report.h"

#include "hoikit/pipeline/image_pairing.h"
#include "hoikit/report/report_values.h"

namespace hoikit {
namespace {

void PrintFailedCameras(const CalibrateSummary& summary, FILE* err) {
  for (const CameraCalibrationResult& c : summary.cameras) {
    if (!c.ok) {
      std::fprintf(err, "hoikit calibrate: camera %s: %s%s\n", c.name.c_str(),
                   c.failure.c_str(),
                   c.hint.empty() ? "" : (" (hint: " + c.hint + ")").c_str());
    }
  }
}

// The moments an accepted rig left out, worst first.
void PrintMomentsLeftOut(const BoardRigSummary& rig, FILE* err) {
  const int n = rig.NumMomentsLeftOut();
  if (n == 0) return;
  std::string names;
  const BoardRigMoment* worst = nullptr;
  for (const BoardRigMoment& m : rig.moments) {
    if (m.used) continue;
    if (worst == nullptr) worst = &m;
    names += (names.empty() ? "" : ", ") + m.name;
  }
  std::fprintf(err,
               "hoikit calibrate: %d of %zu shared moments left out of the rig, their "
               "views disagree (are they of the same moment?): %s; the worst: %s's view "
               "%.3g px in the rig against %.3g px alone\n",
               n, rig.moments.size(), names.c_str(), worst->camera.c_str(), worst->rms_px,
               worst->alone_rms_px);
}

}  // namespace

void PrintCalibrate(const CalibrateSummary& summary, FILE* out) {
  std::fprintf(out, "Calibration - reprojection error (px), seed 004 Table 6.1\n");
  std::fprintf(out, "%-10s %7s %7s %7s %7s %8s %6s %5s %9s %9s %8s %8s %6s %8s\n",
               "camera", "rms", "mean", "median", "std", "corners", "views", "rej", "fx",
               "fy", "cx", "cy", "cover", "corner1s");
  for (const CameraCalibrationResult& c : summary.cameras) {
    if (!c.ok) {
      std::fprintf(out, "%-10s FAILED: %s\n", c.name.c_str(), c.failure.c_str());
      continue;
    }
    const IntrinsicsSummary& s = c.intrinsics;
    std::fprintf(out,
                 "%-10s %7.4f %7.4f %7.4f %7.4f %8d %6d %5d %9.3f %9.3f %8.3f %8.3f "
                 "%5.0f%% %8.3f\n",
                 c.name.c_str(), s.stats.rms_px, s.stats.mean_px, s.stats.median_px,
                 s.stats.std_px, s.stats.count, s.views_used, s.views_rejected,
                 s.camera.fx(), s.camera.fy(), s.camera.cx(), s.camera.cy(),
                 100 * s.coverage.fraction, s.corner_sigma_px);
  }
  std::fprintf(out,
               "(corner1s: 1-sigma of the projection at the image corners, px, where the "
               "distortion is extrapolated beyond the outermost board corner)\n");
  for (const CameraCalibrationResult& c : summary.cameras) {
    if (c.ok && c.alone) {
      const IntrinsicsSummary& a = *c.alone;
      std::fprintf(out,
                   "  %s: the joint values of the shared-board rig (what the rig file "
                   "holds; corner1s from the camera alone); calibrated alone: rms %.4f, "
                   "fx %.3f, fy %.3f, cx %.3f, cy %.3f\n",
                   c.name.c_str(), a.stats.rms_px, a.camera.fx(), a.camera.fy(),
                   a.camera.cx(), a.camera.cy());
    }
    if (c.detector_switched) {
      std::fprintf(out,
                   "  %s: the classic chessboard search kept missing boards sb found; "
                   "the rest went to sb alone (boards found: classic %d, sb %d)\n",
                   c.name.c_str(), c.boards_by_classic, c.boards_by_sb);
    }
    if (!c.ok && !c.hint.empty())
      std::fprintf(out, "  %s: hint: %s\n", c.name.c_str(), c.hint.c_str());
    if (!c.unreadable.empty()) {
      std::fprintf(out, "  %s: skipped unreadable images: %s\n", c.name.c_str(),
                   JoinShortened(c.unreadable).c_str());
    }
    if (!c.decode_warnings.empty()) {
      std::fprintf(out, "  %s: images decoded with warnings (used as decoded): %s\n",
                   c.name.c_str(), JoinShortened(c.decode_warnings).c_str());
    }
    if (!c.board_not_found.empty()) {
      std::fprintf(out, "  %s: board not found in %zu of %zu images: %s\n",
                   c.name.c_str(), c.board_not_found.size(), c.images.size(),
                   JoinShortened(c.board_not_found).c_str());
    }
    for (const ViewResult& v : c.intrinsics.views) {
      if (!v.used) {
        std::fprintf(out, "  %s: view %s rejected: %s\n", c.name.c_str(), v.name.c_str(),
                     v.reject_reason.c_str());
      }
    }
    for (const std::string& w : c.intrinsics.warnings) {
      std::fprintf(out, "  %s: warning: %s\n", c.name.c_str(), w.c_str());
    }
    if (!c.output.empty())
      std::fprintf(out, "  %s: wrote %s\n", c.name.c_str(), c.output.c_str());
  }
  std::fprintf(out, "calibrate: %.2f s\n", summary.seconds);
}

nlohmann::json CalibrateJson(const CalibrateSummary& summary) {
  nlohmann::json json;
  json["cameras"] = nlohmann::json::object();
  json["statistics"] = nlohmann::json::object();
  json["failed"] = nlohmann::json::object();
  for (const CameraCalibrationResult& c : summary.cameras) {
    if (!c.ok) {
      json["failed"][c.name] = {{"error", c.failure}, {"hint", c.hint}};
      continue;
    }
    const IntrinsicsSummary& s = c.intrinsics;
    nlohmann::json dist = nlohmann::json::array();
    for (double d : s.camera.Distortion()) dist.push_back(JsonNumberOrNull(d));
    json["cameras"][c.name] = {{"rms_px", JsonNumberOrNull(s.stats.rms_px)},
                               {"fx", JsonNumberOrNull(s.camera.fx())},
                               {"fy", JsonNumberOrNull(s.camera.fy())},
                               {"cx", JsonNumberOrNull(s.camera.cx())},
                               {"cy", JsonNumberOrNull(s.camera.cy())},
                               {"dist", dist},
                               {"views_used", s.views_used},
                               {"views_rejected", s.views_rejected},
                               {"intrinsics", c.alone ? "joint" : "alone"},
                               {"boards_by_classic", c.boards_by_classic},
                               {"boards_by_sb", c.boards_by_sb},
                               {"detector_switched", c.detector_switched}};
    if (c.alone) {
      const IntrinsicsSummary& a = *c.alone;
      nlohmann::json alone_dist = nlohmann::json::array();
      for (double d : a.camera.Distortion()) alone_dist.push_back(JsonNumberOrNull(d));
      json["cameras"][c.name]["alone"] = {{"rms_px", JsonNumberOrNull(a.stats.rms_px)},
                                          {"fx", JsonNumberOrNull(a.camera.fx())},
                                          {"fy", JsonNumberOrNull(a.camera.fy())},
                                          {"cx", JsonNumberOrNull(a.camera.cx())},
                                          {"cy", JsonNumberOrNull(a.camera.cy())},
                                          {"dist", alone_dist}};
    }
    nlohmann::json rejected = nlohmann::json::object();
    for (const ViewResult& v : s.views) {
      if (!v.used) rejected[v.name] = v.reject_reason;
    }
    json["statistics"][c.name] = {
        {"model", std::string(CameraModelName(s.camera.model))},
        {"mean_px", JsonNumberOrNull(s.stats.mean_px)},
        {"median_px", JsonNumberOrNull(s.stats.median_px)},
        {"std_px", JsonNumberOrNull(s.stats.std_px)},
        {"max_px", JsonNumberOrNull(s.stats.max_px)},
        {"corners", s.stats.count},
        {"coverage", JsonNumberOrNull(s.coverage.fraction)},
        {"outer_coverage", JsonNumberOrNull(s.coverage.outer_fraction)},
        {"corner_sigma_px", JsonNumberOrNull(s.corner_sigma_px)},
        {"board_not_found", c.board_not_found},
        {"unreadable", c.unreadable},
        {"decode_warnings", c.decode_warnings},
        {"rejected_views", rejected},
        {"warnings", s.warnings}};
  }
  json["timing_s"] = {{"calibrate", summary.seconds}};
  return json;
}

void PrintBoardRig(const BoardRigSummary& rig, FILE* out) {
  std::fprintf(out, "\nShared-board extrinsics (reference %s), %d board poses\n",
               rig.cameras.empty() ? "-" : rig.cameras[0].name.c_str(), rig.num_moments);
  std::fprintf(out, "%-10s %10s %9s %9s %9s %9s %7s\n", "camera", "baseline_m", "x_m",
               "y_m", "z_m", "rms_px", "shared");
  for (const BoardRigCameraResult& c : rig.cameras) {
    if (!c.connected) {
      std::fprintf(out, "%-10s not connected to the reference\n", c.name.c_str());
      continue;
    }
    const Eigen::Vector3d centre = c.cam_from_ref.Inverse().translation;
    std::fprintf(out, "%-10s %10.5f %9.5f %9.5f %9.5f %9.4f %7d\n", c.name.c_str(),
                 c.baseline_m, centre.x(), centre.y(), centre.z(), c.stats.rms_px,
                 c.shared_views);
  }
}

nlohmann::json BoardRigJson(const BoardRigSummary& rig) {
  nlohmann::json json = nlohmann::json::object();
  for (const BoardRigCameraResult& c : rig.cameras) {
    if (!c.connected) continue;
    json[c.name] = {{"cam_from_ref", RowMajorJson(c.cam_from_ref.ToMatrix4())},
                    {"baseline_m", c.baseline_m}};
  }
  return json;
}
nlohmann::json BoardRigMomentsJson(const BoardRigSummary& rig) {
  nlohmann::json json = nlohmann::json::array();
  for (const BoardRigMoment& m : rig.moments) {
    json.push_back({{"moment", m.name},
                    {"used", m.used},
                    {"cameras", m.num_cameras},
                    {"worst_camera", m.camera},
                    {"rms_px", JsonNumberOrNull(m.rms_px)},
                    {"alone_rms_px", JsonNumberOrNull(m.alone_rms_px)},
                    {"disagreement", JsonNumberOrNull(m.disagreement)},
                    {"other_camera", m.other},
                    {"rotation_deg", JsonNumberOrNull(m.rotation_deg)},
                    {"translation_m", JsonNumberOrNull(m.translation_m)}});
  }
  return json;
}

nlohmann::json CalibrateImagesJson(const CalibrateImagesSummary& summary) {
  nlohmann::json json = CalibrateJson(summary.calibration);
  if (!summary.has_board_rig) return json;
  const BoardRigStageResult& rig = summary.board_rig;
  json["moments_matched_by"] = MomentMatchName(rig.moments_matched_by);
  if (rig.ok) {
    json["extrinsics"] = BoardRigJson(rig.rig);
  } else {
    json["extrinsics_failure"] = rig.failure;
  }
  if (!rig.rig.moments.empty()) json["moments"] = BoardRigMomentsJson(rig.rig);
  return json;
}

void PrintCalibrateReport(const CalibrateSummary& summary, bool json, FILE* out,
                          FILE* err) {
  if (json) {
    std::fprintf(out, "%s\n", CalibrateJson(summary).dump(2).c_str());
  } else {
    PrintCalibrate(summary, out);
  }
  PrintFailedCameras(summary, err);
}

void PrintCalibrateImagesReport(const CalibrateImagesSummary& summary, bool json,
                                FILE* out, FILE* err) {
  if (!json) PrintCalibrate(summary.calibration, out);
  const BoardRigStageResult& rig = summary.board_rig;
  if (summary.has_board_rig && !rig.ok) {
    std::fprintf(err, "hoikit calibrate: no shared-board extrinsics: %s\n",
                 rig.failure.c_str());
    for (const auto& [camera, path] : summary.intrinsics_written) {
      std::fprintf(err, "hoikit calibrate: wrote the intrinsics of %s to %s\n",
                   camera.c_str(), path.c_str());
    }
  } else if (summary.has_board_rig) {
    if (rig.moments_matched_by == MomentMatch::kNumberInName) {
      std::fprintf(err,
                   "hoikit calibrate: no file name is shared between the cameras' "
                   "folders; views are paired by the number in their names (left01.jpg "
                   "= right01.jpg)\n");
    }
    if (!json) PrintBoardRig(rig.rig, out);
    PrintMomentsLeftOut(rig.rig, err);
    for (const std::string& name : rig.rig.unconnected) {
      std::fprintf(err,
                   "hoikit calibrate: camera %s never sees the board together with "
                   "another camera; left out of %s\n",
                   name.c_str(), summary.out.c_str());
    }
  }
  if (json) std::fprintf(out, "%s\n", CalibrateImagesJson(summary).dump(2).c_str());
  PrintFailedCameras(summary.calibration, err);
}

}  // namespace hoikit
