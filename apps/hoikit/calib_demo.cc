#include "calib_demo.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "calib_report.h"
#include "track_print.h"

namespace hoikit::cli {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void PrintDemoTable(const CalibrateSummary& calibrate, const LocateSummary& locate,
                    const CompareSummary& compare) {
  std::printf("\n%-7s | %-30s | %-30s | %s\n", "", "Table 6.1 calibration (px)",
              "Table 6.2 camera pose (px)", "against ground truth");
  std::printf(
      "%-7s | %6s %6s %6s %8s | %6s %6s %6s %8s | %8s %8s %6s %6s %7s %8s %8s | %6s %6s "
      "%5s\n",
      "camera", "mean", "median", "std", "corners", "mean", "median", "std", "markers",
      "fx_rel", "fy_rel", "cx_px", "cy_px", "dist_px", "rot_deg", "trans_mm", "rms",
      "det", "ratio");
  for (std::size_t i = 0; i < compare.cameras.size(); ++i) {
    const CameraComparison& c = compare.cameras[i];
    std::printf("%-7s |", c.name.c_str());
    const CameraCalibrationResult* cal =
        i < calibrate.cameras.size() && calibrate.cameras[i].ok ? &calibrate.cameras[i]
                                                                : nullptr;
    if (cal != nullptr) {
      const ErrorStats& s = cal->intrinsics.stats;
      std::printf(" %6.3f %6.3f %6.3f %8d |", s.mean_px, s.median_px, s.std_px, s.count);
    } else {
      std::printf(" %-30s |", "failed");
    }
    const CameraLocateResult* loc =
        i < locate.cameras.size() && locate.cameras[i].ok ? &locate.cameras[i] : nullptr;
    if (loc != nullptr) {
      const ErrorStats& s = loc->extrinsics.stats;
      std::printf(" %6.3f %6.3f %6.3f %8d |", s.mean_px, s.median_px, s.std_px,
                  loc->extrinsics.num_markers);
    } else {
      std::printf(" %-30s |", "failed");
    }
    if (c.has_intrinsics) {
      std::printf(" %8.1e %8.1e %6.3f %6.3f %7.3f", c.intrinsics.fx_rel_err,
                  c.intrinsics.fy_rel_err, c.intrinsics.cx_err_px, c.intrinsics.cy_err_px,
                  c.intrinsics.dist_max_px);
    } else {
      std::printf(" %8s %8s %6s %6s %7s", "-", "-", "-", "-", "-");
    }
    if (c.has_pose) {
      std::printf(" %8.4f %8.3f |", c.pose.rot_err_deg, c.pose.trans_err_mm);
    } else {
      std::printf(" %8s %8s |", "-", "-");
    }
    // Calibration RMS against the detector's own corner error (from the true corners).
    const double ratio = CalibRmsRatio(c);
    if (std::isfinite(ratio)) {
      std::printf(" %6.3f %6.3f %5.2f\n", c.calib_rms_px, c.calib_detect_rms_px, ratio);
    } else {
      std::printf(" %6s %6s %5s\n", "-", "-", "-");
    }
  }
  std::printf(
      "(seed 004 reported about 2 px for Table 6.1 and 3 px for Table 6.2 on its GoPro "
      "rig, without ground truth; rms = calibration RMS, det = RMS of the detected "
      "corners against the true ones, ratio = rms / det, issue 3 asks <= 1.2)\n");
}

}  // namespace

int RunDemoStages(const std::function<int()>& simulate, const std::string& session,
                  bool json) {
  Timing timing;
  auto start = std::chrono::steady_clock::now();
  int saved_stdout = -1;
  if (json) {
    std::fflush(stdout);
    saved_stdout = dup(STDOUT_FILENO);
    dup2(STDERR_FILENO, STDOUT_FILENO);
  }
  const int simulated = simulate();
  if (json) {
    std::fflush(stdout);
    dup2(saved_stdout, STDOUT_FILENO);
    close(saved_stdout);
  }
  if (simulated != 0) return simulated;
  timing["simulate"] = SecondsSince(start);
  const CalibrateSummary calibrate = CalibrateSession(session, {});
  timing["calibrate"] = calibrate.seconds;
  const LocateSummary locate = LocateSession(session, {});
  timing["locate"] = locate.seconds;
  const TrackStageSummary track = RunTrackAfterLocate(session, locate);  // issue 4
  timing["track"] = track.seconds;
  start = std::chrono::steady_clock::now();
  const CompareSummary compare = CompareSession(session);
  timing["compare"] = SecondsSince(start);
  if (json) {
    nlohmann::json out = CompareJson(compare, timing);
    AddTrackComparisonJson(session, &out);  // issue 4
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    std::printf("\n");
    PrintCalibrate(calibrate, stdout);
    std::printf("\n");
    PrintLocate(locate, stdout);
    PrintDemoTable(calibrate, locate, compare);
    if (track.steps_total > 0) {  // issue 4
      std::printf("\n");
      PrintTrack(track, stdout);
      PrintTrackComparison(session, stdout);
    }
  }
  return calibrate.NumFailed() + locate.NumFailed() > 0 ? 3 : 0;
}

}  // namespace hoikit::cli
