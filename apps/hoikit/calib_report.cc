#include "calib_report.h"

#include <cmath>

#include "hoikit/core/error.h"

namespace hoikit::cli {
namespace {

// JSON has no NaN; a value that could not be computed is null.
nlohmann::json Num(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

std::string Join(const std::vector<std::string>& items, std::size_t max_items = 8) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < max_items; ++i) {
    out += (i ? ", " : "") + items[i];
  }
  if (items.size() > max_items)
    out += ", ... (" + std::to_string(items.size()) + " in all)";
  return out;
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
    std::fprintf(
        out,
        "%-10s %7.4f %7.4f %7.4f %7.4f %8d %6d %5d %9.3f %9.3f %8.3f %8.3f %5.0f%% %8.3f\n",
        c.name.c_str(), s.stats.rms_px, s.stats.mean_px, s.stats.median_px,
        s.stats.std_px, s.stats.count, s.views_used, s.views_rejected, s.camera.fx(),
        s.camera.fy(), s.camera.cx(), s.camera.cy(), 100 * s.coverage.fraction,
        s.corner_sigma_px);
  }
  std::fprintf(out,
               "(corner1s: 1-sigma of the projection at the image corners, px, where the "
               "distortion is extrapolated beyond the outermost board corner)\n");
  for (const CameraCalibrationResult& c : summary.cameras) {
    if (!c.ok && !c.hint.empty())
      std::fprintf(out, "  %s: hint: %s\n", c.name.c_str(), c.hint.c_str());
    if (!c.unreadable.empty()) {
      std::fprintf(out, "  %s: skipped unreadable images: %s\n", c.name.c_str(),
                   Join(c.unreadable).c_str());
    }
    if (!c.board_not_found.empty()) {
      std::fprintf(out, "  %s: board not found in %zu of %zu images: %s\n",
                   c.name.c_str(), c.board_not_found.size(), c.images.size(),
                   Join(c.board_not_found).c_str());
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
    for (double d : s.camera.Distortion()) dist.push_back(Num(d));
    json["cameras"][c.name] = {
        {"rms_px", Num(s.stats.rms_px)}, {"fx", Num(s.camera.fx())},
        {"fy", Num(s.camera.fy())},      {"cx", Num(s.camera.cx())},
        {"cy", Num(s.camera.cy())},      {"dist", dist},
        {"views_used", s.views_used},    {"views_rejected", s.views_rejected}};
    nlohmann::json rejected = nlohmann::json::object();
    for (const ViewResult& v : s.views) {
      if (!v.used) rejected[v.name] = v.reject_reason;
    }
    json["statistics"][c.name] = {{"model", std::string(CameraModelName(s.camera.model))},
                                  {"mean_px", Num(s.stats.mean_px)},
                                  {"median_px", Num(s.stats.median_px)},
                                  {"std_px", Num(s.stats.std_px)},
                                  {"max_px", Num(s.stats.max_px)},
                                  {"corners", s.stats.count},
                                  {"coverage", Num(s.coverage.fraction)},
                                  {"outer_coverage", Num(s.coverage.outer_fraction)},
                                  {"corner_sigma_px", Num(s.corner_sigma_px)},
                                  {"board_not_found", c.board_not_found},
                                  {"unreadable", c.unreadable},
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
    nlohmann::json pose = nlohmann::json::array();
    const Eigen::Matrix4d m = c.cam_from_ref.ToMatrix4();
    for (int r = 0; r < 4; ++r) {
      for (int k = 0; k < 4; ++k) pose.push_back(m(r, k));
    }
    json[c.name] = {{"cam_from_ref", pose}, {"baseline_m", c.baseline_m}};
  }
  return json;
}

void PrintLocate(const LocateSummary& summary, FILE* out) {
  std::fprintf(out,
               "Camera pose estimation - reprojection error (px), seed 004 Table 6.2\n");
  std::fprintf(out, "%-10s %7s %7s %7s %7s %8s %8s %8s %8s\n", "camera", "mean", "median",
               "std", "rms", "markers", "distinct", "unknown", "outlier");
  for (const CameraLocateResult& c : summary.cameras) {
    if (!c.ok) {
      std::fprintf(out, "%-10s FAILED: %s\n", c.name.c_str(), c.failure.c_str());
      continue;
    }
    const CameraExtrinsics& e = c.extrinsics;
    std::fprintf(out, "%-10s %7.4f %7.4f %7.4f %7.4f %8d %8d %8d %8d\n", c.name.c_str(),
                 e.stats.mean_px, e.stats.median_px, e.stats.std_px, e.stats.rms_px,
                 e.num_markers, e.num_distinct_markers, e.unknown_id_detections,
                 e.outlier_detections);
  }
  for (const CameraLocateResult& c : summary.cameras) {
    if (!c.unreadable.empty()) {
      std::fprintf(out, "  %s: skipped unreadable images: %s\n", c.name.c_str(),
                   Join(c.unreadable).c_str());
    }
    if (!c.extrinsics.unknown_ids.empty()) {
      std::vector<std::string> ids;
      for (int id : c.extrinsics.unknown_ids) ids.push_back(std::to_string(id));
      std::fprintf(out, "  %s: ignored %d detections of ids not in the box map: %s\n",
                   c.name.c_str(), c.extrinsics.unknown_id_detections, Join(ids).c_str());
    }
  }
  if (!summary.output.empty()) std::fprintf(out, "wrote %s\n", summary.output.c_str());
  std::fprintf(out, "locate: %.2f s (detection %.2f s, solve %.2f s)\n", summary.seconds,
               summary.detect_s, summary.solve_s);
}

nlohmann::json LocateJson(const LocateSummary& summary) {
  nlohmann::json json;
  json["cameras"] = nlohmann::json::object();
  json["failed"] = nlohmann::json::object();
  for (const CameraLocateResult& c : summary.cameras) {
    if (!c.ok) {
      json["failed"][c.name] = {{"error", c.failure}};
      continue;
    }
    const CameraExtrinsics& e = c.extrinsics;
    nlohmann::json pose = nlohmann::json::array();
    const Eigen::Matrix4d m = e.cam_from_box.ToMatrix4();
    for (int r = 0; r < 4; ++r) {
      for (int k = 0; k < 4; ++k) pose.push_back(m(r, k));
    }
    json["cameras"][c.name] = {{"cam_from_box", pose},
                               {"mean_px", Num(e.stats.mean_px)},
                               {"median_px", Num(e.stats.median_px)},
                               {"std_px", Num(e.stats.std_px)},
                               {"rms_px", Num(e.stats.rms_px)},
                               {"markers", e.num_markers},
                               {"distinct_markers", e.num_distinct_markers},
                               {"unknown_id_detections", e.unknown_id_detections},
                               {"unknown_ids", e.unknown_ids},
                               {"outlier_detections", e.outlier_detections},
                               {"other_body_detections", c.other_body_detections},
                               {"unreadable", c.unreadable}};
  }
  json["output"] = summary.output.string();
  json["timing_s"] = {{"locate", summary.seconds},
                      {"locate_detect", summary.detect_s},
                      {"locate_solve", summary.solve_s}};
  return json;
}

// Calibration RMS over the detector's own corner error (detected vs true corners):
// about 1 at the noise floor. NaN when the detector's error is unknown.
double CalibRmsRatio(const CameraComparison& c) {
  if (!c.has_intrinsics || c.calib_detect_rms_px <= 0.0) return std::nan("");
  return c.calib_rms_px / c.calib_detect_rms_px;
}

void PrintCompare(const CompareSummary& summary, FILE* out) {
  std::fprintf(
      out, "Against ground truth (calibration RMS vs the detector's own corner error)\n");
  if (!summary.reference.empty()) {
    std::fprintf(out, "poses relative to camera %s (cam_from_%s)\n",
                 summary.reference.c_str(), summary.reference.c_str());
  }
  std::fprintf(out, "%-10s %9s %9s %7s %7s %8s %8s %8s %8s %8s %6s %8s %8s\n", "camera",
               "fx_rel", "fy_rel", "cx_px", "cy_px", "dist_px", "rot_deg", "trans_mm",
               "calib_px", "detect_px", "ratio", "locate_px", "mdet_px");
  auto px = [out](double v) {
    if (v < 0.0 || !std::isfinite(v)) {
      std::fprintf(out, " %8s", "-");
    } else {
      std::fprintf(out, " %8.4f", v);
    }
  };
  for (const CameraComparison& c : summary.cameras) {
    std::fprintf(out, "%-10s", c.name.c_str());
    if (c.has_intrinsics) {
      std::fprintf(out, " %9.2e %9.2e %7.3f %7.3f %8.3f", c.intrinsics.fx_rel_err,
                   c.intrinsics.fy_rel_err, c.intrinsics.cx_err_px,
                   c.intrinsics.cy_err_px, c.intrinsics.dist_max_px);
    } else {
      std::fprintf(out, " %9s %9s %7s %7s %8s", "-", "-", "-", "-", "-");
    }
    if (c.has_pose) {
      std::fprintf(out, " %8.4f %8.3f", c.pose.rot_err_deg, c.pose.trans_err_mm);
    } else {
      std::fprintf(out, " %8s %8s", "-", "-");
    }
    px(c.has_intrinsics ? c.calib_rms_px : -1.0);
    px(c.calib_detect_rms_px);
    const double ratio = CalibRmsRatio(c);
    if (std::isfinite(ratio)) {
      std::fprintf(out, " %6.3f", ratio);
    } else {
      std::fprintf(out, " %6s", "-");
    }
    px(c.has_pose ? c.locate_reproj_mean_px : -1.0);
    px(c.marker_detect_rms_px);
    std::fprintf(out, "\n");
  }
  for (const std::string& name : summary.unknown_cameras) {
    std::fprintf(out, "  %s: not in the ground truth, not compared\n", name.c_str());
  }
}

nlohmann::json CompareJson(const CompareSummary& summary, const Timing& timing) {
  nlohmann::json json;
  json["cameras"] = nlohmann::json::object();
  auto value = [](bool ok, double v) { return ok ? Num(v) : nlohmann::json(nullptr); };
  for (const CameraComparison& c : summary.cameras) {
    json["cameras"][c.name] = {
        {"fx_rel_err", value(c.has_intrinsics, c.intrinsics.fx_rel_err)},
        {"fy_rel_err", value(c.has_intrinsics, c.intrinsics.fy_rel_err)},
        {"cx_err_px", value(c.has_intrinsics, c.intrinsics.cx_err_px)},
        {"cy_err_px", value(c.has_intrinsics, c.intrinsics.cy_err_px)},
        {"dist_max_px", value(c.has_intrinsics, c.intrinsics.dist_max_px)},
        {"rot_err_deg", value(c.has_pose, c.pose.rot_err_deg)},
        {"trans_err_mm", value(c.has_pose, c.pose.trans_err_mm)},
        {"calib_rms_px", value(c.has_intrinsics, c.calib_rms_px)},
        {"locate_reproj_mean_px", value(c.has_pose, c.locate_reproj_mean_px)},
        // The detector's own corner error and the calibration RMS over it (issue 3:
        // at most 1.2 at the noise floor); null when the true corners are unknown.
        {"calib_detect_rms_px", value(c.calib_detect_rms_px >= 0, c.calib_detect_rms_px)},
        {"calib_rms_ratio", Num(CalibRmsRatio(c))},
        {"marker_detect_rms_px",
         value(c.marker_detect_rms_px >= 0, c.marker_detect_rms_px)}};
  }
  if (!summary.reference.empty()) json["reference"] = summary.reference;
  if (!summary.unknown_cameras.empty()) json["unknown_cameras"] = summary.unknown_cameras;
  json["timing_s"] = timing;
  return json;
}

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

}  // namespace hoikit::cli
