#include "hoikit/report/demo_report.h"

#include <cmath>

#include "hoikit/report/calibrate_report.h"
#include "hoikit/report/compare_report.h"
#include "hoikit/report/locate_report.h"
#include "hoikit/report/track_report.h"

namespace hoikit {
namespace {

// One row per camera: seed 004's Tables 6.1 and 6.2 beside the ground-truth errors.
void PrintDemoTable(const CalibrateSummary& calibrate, const LocateSummary& locate,
                    const CompareSummary& compare, FILE* out) {
  std::fprintf(out, "\n%-7s | %-30s | %-30s | %s\n", "", "Table 6.1 calibration (px)",
               "Table 6.2 camera pose (px)", "against ground truth");
  std::fprintf(
      out,
      "%-7s | %6s %6s %6s %8s | %6s %6s %6s %8s | %8s %8s %6s %6s %7s %8s %8s | %6s %6s "
      "%5s\n",
      "camera", "mean", "median", "std", "corners", "mean", "median", "std", "markers",
      "fx_rel", "fy_rel", "cx_px", "cy_px", "dist_px", "rot_deg", "trans_mm", "rms",
      "det", "ratio");
  for (std::size_t i = 0; i < compare.cameras.size(); ++i) {
    const CameraComparison& c = compare.cameras[i];
    std::fprintf(out, "%-7s |", c.name.c_str());
    const CameraCalibrationResult* cal =
        i < calibrate.cameras.size() && calibrate.cameras[i].ok ? &calibrate.cameras[i]
                                                                : nullptr;
    if (cal != nullptr) {
      const ErrorStats& s = cal->intrinsics.stats;
      std::fprintf(out, " %6.3f %6.3f %6.3f %8d |", s.mean_px, s.median_px, s.std_px,
                   s.count);
    } else {
      std::fprintf(out, " %-30s |", "failed");
    }
    const CameraLocateResult* loc =
        i < locate.cameras.size() && locate.cameras[i].ok ? &locate.cameras[i] : nullptr;
    if (loc != nullptr) {
      const ErrorStats& s = loc->extrinsics.stats;
      std::fprintf(out, " %6.3f %6.3f %6.3f %8d |", s.mean_px, s.median_px, s.std_px,
                   loc->extrinsics.num_markers);
    } else {
      std::fprintf(out, " %-30s |", "failed");
    }
    if (c.has_intrinsics) {
      std::fprintf(out, " %8.1e %8.1e %6.3f %6.3f %7.3f", c.intrinsics.fx_rel_err,
                   c.intrinsics.fy_rel_err, c.intrinsics.cx_err_px,
                   c.intrinsics.cy_err_px, c.intrinsics.dist_max_px);
    } else {
      std::fprintf(out, " %8s %8s %6s %6s %7s", "-", "-", "-", "-", "-");
    }
    if (c.has_pose) {
      std::fprintf(out, " %8.4f %8.3f |", c.pose.rot_err_deg, c.pose.trans_err_mm);
    } else {
      std::fprintf(out, " %8s %8s |", "-", "-");
    }
    // Calibration RMS against the detector's own corner error (from the true corners).
    const double ratio = CalibRmsRatio(c);
    if (std::isfinite(ratio)) {
      std::fprintf(out, " %6.3f %6.3f %5.2f\n", c.calib_rms_px, c.calib_detect_rms_px,
                   ratio);
    } else {
      std::fprintf(out, " %6s %6s %5s\n", "-", "-", "-");
    }
  }
  std::fprintf(
      out,
      "(the mass-distribution thesis reported about 2 px for its Table 6.1 and 3 px for "
      "its Table 6.2 on its GoPro rig, without ground truth; rms = calibration RMS, det = RMS of the detected "
      "corners against the true ones, ratio = rms / det, target <= 1.2)\n");
}

}  // namespace

nlohmann::json DemoJson(const DemoSummary& summary) {
  return CompareJson(summary.compare, summary.Timing());
}

void PrintDemo(const DemoSummary& summary, FILE* out) {
  const RunSummary& stages = summary.stages;
  std::fprintf(out, "\n");
  PrintCalibrate(stages.calibrate, out);
  std::fprintf(out, "\n");
  PrintLocate(stages.locate, out);
  PrintDemoTable(stages.calibrate, stages.locate, summary.compare, out);
  if (stages.Tracked()) {
    std::fprintf(out, "\n");
    PrintTrack(stages.track, out);
    PrintTrackComparison(summary.compare.tracking, out);
  }
}

void PrintDemoReport(const DemoSummary& summary, bool json, FILE* out) {
  if (json) {
    std::fprintf(out, "%s\n", DemoJson(summary).dump(2).c_str());
  } else {
    PrintDemo(summary, out);
  }
}

}  // namespace hoikit
