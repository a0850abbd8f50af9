#include "hoikit/report/compare_report.h"

#include <cmath>

#include "hoikit/report/report_values.h"

namespace hoikit {
namespace {

nlohmann::json BodyJson(const BodyTrackComparison& c, bool fingertip) {
  nlohmann::json j = {{"rot_err_deg_max", c.rot_err_deg_max},
                      {"trans_err_mm_max", c.trans_err_mm_max},
                      {"rot_err_deg_rms", c.rot_err_deg_rms},
                      {"trans_err_mm_rms", c.trans_err_mm_rms},
                      {"steps_tracked", c.steps_tracked}};
  if (c.reproj_mean_px) j["reproj_mean_px"] = *c.reproj_mean_px;
  nlohmann::json steps = nlohmann::json::array();
  for (const BodyTrackComparison::Step& s : c.steps) {
    nlohmann::json sj = {{"step", s.step},
                         {"num_cameras", s.num_cameras},
                         {"rot_err_deg", s.rot_err_deg},
                         {"trans_err_mm", s.trans_err_mm}};
    if (s.rot_sigma_deg >= 0.0) {
      sj["rot_sigma_deg"] = s.rot_sigma_deg;
      sj["trans_sigma_mm"] = s.trans_sigma_mm;
    }
    steps.push_back(sj);
  }
  j["per_step"] = steps;
  if (fingertip) {
    j["steps_multiview"] = c.steps_multiview;
    j["rot_err_deg_max_multiview"] = c.rot_err_deg_max_multiview;
    j["trans_err_mm_max_multiview"] = c.trans_err_mm_max_multiview;
    if (c.contact_err_mm_max) j["contact_err_mm_max"] = *c.contact_err_mm_max;
  } else {
    j["steps_total"] = c.steps_total;
  }
  return j;
}

}  // namespace

nlohmann::json TrackComparisonJson(const TrackComparison& comparison) {
  nlohmann::json j = nlohmann::json::object();
  if (!comparison.has_results) return j;
  j["object"] = BodyJson(comparison.object, false);
  j["fingertips"] = nlohmann::json::object();
  for (const auto& [finger, c] : comparison.fingertips) {
    j["fingertips"][finger] = BodyJson(c, true);
  }
  return j;
}

void PrintTrackComparison(const TrackComparison& c, FILE* out) {
  if (!c.has_results) return;
  std::fprintf(out, "\nTracking against the ground truth (max over steps)\n");
  std::fprintf(out, "  %-8s %6s %10s %10s %9s %10s %10s %10s\n", "body", "steps",
               "rot deg", "trans mm", "reproj px", "rot 2+cam", "trans 2+cam",
               "contact mm");
  auto reproj = [](const BodyTrackComparison& b) {
    return b.reproj_mean_px ? *b.reproj_mean_px : -1.0;
  };
  std::fprintf(out, "  %-8s %2d/%-3d %10.4f %10.4f %9.4f\n", "object",
               c.object.steps_tracked, c.object.steps_total, c.object.rot_err_deg_max,
               c.object.trans_err_mm_max, reproj(c.object));
  for (const auto& [finger, b] : c.fingertips) {
    std::fprintf(out, "  %-8s %2d/%-3d %10.4f %10.4f %9.4f %10.4f %10.4f %10.4f\n",
                 finger.c_str(), b.steps_tracked, b.steps_total, b.rot_err_deg_max,
                 b.trans_err_mm_max, reproj(b), b.rot_err_deg_max_multiview,
                 b.trans_err_mm_max_multiview, b.contact_err_mm_max.value_or(-1.0));
  }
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

nlohmann::json CompareJson(const CompareSummary& summary,
                           const std::map<std::string, double>& timing) {
  nlohmann::json json;
  json["cameras"] = nlohmann::json::object();
  auto value = [](bool ok, double v) {
    return ok ? JsonNumberOrNull(v) : nlohmann::json(nullptr);
  };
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
        // The detector's own corner error and the calibration RMS over it (at most
        // 1.2 at the noise floor); null when the true corners are unknown.
        {"calib_detect_rms_px", value(c.calib_detect_rms_px >= 0, c.calib_detect_rms_px)},
        {"calib_rms_ratio", JsonNumberOrNull(CalibRmsRatio(c))},
        {"marker_detect_rms_px",
         value(c.marker_detect_rms_px >= 0, c.marker_detect_rms_px)}};
  }
  if (!summary.reference.empty()) json["reference"] = summary.reference;
  if (!summary.unknown_cameras.empty()) json["unknown_cameras"] = summary.unknown_cameras;
  json["timing_s"] = timing;
  // The track stage's results against the truth: "object" and "fingertips".
  const nlohmann::json tracking = TrackComparisonJson(summary.tracking);
  for (auto it = tracking.begin(); it != tracking.end(); ++it)
    json[it.key()] = it.value();
  return json;
}

void PrintCompareReport(const CompareSummary& summary, bool json, FILE* out) {
  if (json) {
    std::fprintf(out, "%s\n", CompareJson(summary, {}).dump(2).c_str());
  } else {
    PrintCompare(summary, out);
    PrintTrackComparison(summary.tracking, out);
  }
}

}  // namespace hoikit
