#include "hoikit/pipeline/compare_stage.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "hoikit/core/error.h"
#include "hoikit/io/calibration/corners_csv.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/session/board_rig_folder.h"
#include "hoikit/io/session/session.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

bool Exists(const fs::path& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

struct SquaredSum {
  double sum_sq = 0.0;
  int count = 0;
  double Rms() const { return count > 0 ? std::sqrt(sum_sq / count) : -1.0; }
};

// Chessboard corners of every detected view against the true ones.
SquaredSum CalibCornerError(const SessionLayout& layout, const std::string& camera) {
  SquaredSum total;
  const fs::path dir = layout.root / "results" / "calib" / camera;
  if (!Exists(dir)) return total;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".csv") continue;
    const fs::path truth_path =
        layout.root / "ground_truth" / "calib" / camera / entry.path().filename();
    if (!Exists(truth_path)) continue;
    std::map<int, Eigen::Vector2d> truth;
    for (const BoardCornerPx& c : ReadBoardCornersCsv(truth_path))
      truth[c.index] = c.pixel;
    for (const BoardCornerPx& c : ReadBoardCornersCsv(entry.path())) {
      const auto it = truth.find(c.index);
      if (it == truth.end()) continue;
      total.sum_sq += (c.pixel - it->second).squaredNorm();
      ++total.count;
    }
  }
  return total;
}

// Marker corners of every capture image against the true ones, matched by (id, corner).
SquaredSum MarkerCornerError(const SessionLayout& layout, const std::string& camera,
                             int steps) {
  SquaredSum total;
  for (int step = 0; step < steps; ++step) {
    const fs::path detected =
        layout.root / "results" / "capture" / StepName(step) / (camera + ".csv");
    const fs::path truth_path = layout.TrueCaptureCorners(step, camera);
    if (!Exists(detected) || !Exists(truth_path)) continue;
    std::map<std::pair<int, int>, Eigen::Vector2d> truth;
    for (const MarkerCornerPx& c : ReadMarkerCornersCsv(truth_path)) {
      truth[{c.id, c.corner}] = c.pixel;
    }
    for (const MarkerCornerPx& c : ReadMarkerCornersCsv(detected)) {
      const auto it = truth.find({c.id, c.corner});
      if (it == truth.end()) continue;
      total.sum_sq += (c.pixel - it->second).squaredNorm();
      ++total.count;
    }
  }
  return total;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

CompareSummary CompareSession(const fs::path& session) {
  const SessionLayout layout(session);
  const SessionSpec spec = ReadSessionSpec(layout.SessionYaml());
  const SessionFiles truth = layout.GroundTruth();
  const SessionFiles results = layout.Results();
  if (!Exists(truth.Rig())) {
    ThrowBadInput("the session has no ground truth", {truth.Rig().string()},
                  "compare works on synthetic sessions (hoikit simulate box)");
  }
  const RigFile true_rig = ReadRigYaml(truth.Rig());
  RigFile rig;
  const bool have_rig = Exists(results.Rig());
  if (have_rig) rig = ReadRigYaml(results.Rig());

  CompareSummary summary;
  for (const std::string& name : spec.cameras) {
    CameraComparison& c = summary.cameras.emplace_back();
    c.name = name;
    const RigCamera* true_camera = true_rig.rig.Find(name);
    if (true_camera == nullptr) {
      ThrowBadInput("camera '" + name + "' is missing from the ground truth",
                    {truth.Rig().string()});
    }
    if (Exists(results.Intrinsics(name))) {
      const Intrinsics estimate = ReadIntrinsicsYaml(results.Intrinsics(name));
      c.has_intrinsics = true;
      c.intrinsics = CompareIntrinsics(true_camera->camera, estimate.camera);
      if (estimate.stats) c.calib_rms_px = estimate.stats->reprojection.rms_px;
    }
    if (have_rig) {
      if (const RigCamera* located = rig.rig.Find(name)) {
        c.has_pose = true;
        c.pose = ComparePoses(true_camera->cam_from_rig, located->cam_from_rig);
        const auto stats = rig.locate.find(name);
        if (stats != rig.locate.end()) c.locate_reproj_mean_px = stats->second.mean_px;
      }
    }
    const SquaredSum calib = CalibCornerError(layout, name);
    c.calib_detect_rms_px = calib.Rms();
    c.calib_detect_count = calib.count;
    const SquaredSum markers = MarkerCornerError(layout, name, spec.num_steps);
    c.marker_detect_rms_px = markers.Rms();
    c.marker_detect_count = markers.count;
  }
  summary.tracking = CompareTracking(session);
  const bool any_result = std::any_of(
      summary.cameras.begin(), summary.cameras.end(), [](const CameraComparison& c) {
        return c.has_intrinsics || c.has_pose || c.calib_detect_count > 0 ||
               c.marker_detect_count > 0;
      });
  if (!any_result && !summary.tracking.has_results) {
    ThrowBadInput("nothing to compare: the session has no results (no "
                  "results/intrinsics/<camera>.yaml, results/rig.yaml or "
                  "results/object_poses.yaml)",
                  {(layout.root / "results").string()},
                  "make them first: hoikit run " + layout.root.string() +
                      " (or hoikit calibrate, hoikit locate and hoikit track)");
  }
  return summary;
}

CompareSummary CompareRigFiles(const fs::path& estimate_path,
                               const fs::path& truth_path) {
  const RigFile truth = ReadRigYaml(truth_path);
  const RigFile estimate = ReadRigYaml(estimate_path);
  if (estimate.rig.cameras.empty()) {
    ThrowBadInput("the rig has no cameras", {estimate_path.string()});
  }
  CompareSummary summary;
  const bool same_frame = truth.frame == estimate.frame && truth.frame != "ref";
  Rigid3d est_rig_from_first, true_rig_from_first;  // identity when same_frame
  if (!same_frame) {
    const RigCamera& first = estimate.rig.cameras.front();
    const RigCamera* true_first = truth.rig.Find(first.name);
    if (true_first == nullptr) {
      ThrowBadInput("the reference camera '" + first.name + "' of " +
                        estimate_path.string() + " is not in the ground truth",
                    {truth_path.string()},
                    "name the cameras as the ground truth does (" +
                        JoinNames(truth.rig.Names()) + ")");
    }
    summary.reference = first.name;
    est_rig_from_first = first.cam_from_rig.Inverse();
    true_rig_from_first = true_first->cam_from_rig.Inverse();
  }
  int shared = 0;
  for (const RigCamera& true_camera : truth.rig.cameras) {
    CameraComparison& c = summary.cameras.emplace_back();
    c.name = true_camera.name;
    const RigCamera* est = estimate.rig.Find(true_camera.name);
    if (est == nullptr) continue;
    ++shared;
    c.has_intrinsics = true;
    c.intrinsics = CompareIntrinsics(true_camera.camera, est->camera);
    c.has_pose = true;
    c.pose = ComparePoses(true_camera.cam_from_rig * true_rig_from_first,
                          est->cam_from_rig * est_rig_from_first);
    const auto calib = estimate.calibration.find(c.name);
    if (calib != estimate.calibration.end())
      c.calib_rms_px = calib->second.reprojection.rms_px;
    const auto stats = estimate.locate.find(c.name);
    if (stats != estimate.locate.end()) c.locate_reproj_mean_px = stats->second.mean_px;
  }
  for (const RigCamera& est : estimate.rig.cameras) {
    if (truth.rig.Find(est.name) == nullptr) summary.unknown_cameras.push_back(est.name);
  }
  if (shared == 0) {
    ThrowBadInput("no camera of " + estimate_path.string() + " is in the ground truth",
                  {truth_path.string()});
  }
  return summary;
}

double CalibRmsRatio(const CameraComparison& c) {
  if (!c.has_intrinsics || c.calib_detect_rms_px <= 0.0) return std::nan("");
  return c.calib_rms_px / c.calib_detect_rms_px;
}

std::string CompareSummary::BriefReport() const {
  int with_intrinsics = 0, with_pose = 0;
  double focal = 0.0, centre = 0.0, rot = 0.0, trans = 0.0;
  for (const CameraComparison& c : cameras) {
    if (c.has_intrinsics) {
      ++with_intrinsics;
      focal = std::max(
          {focal, std::abs(c.intrinsics.fx_rel_err), std::abs(c.intrinsics.fy_rel_err)});
      centre = std::max(
          {centre, std::abs(c.intrinsics.cx_err_px), std::abs(c.intrinsics.cy_err_px)});
    }
    if (c.has_pose) {
      ++with_pose;
      rot = std::max(rot, c.pose.rot_err_deg);
      trans = std::max(trans, c.pose.trans_err_mm);
    }
  }
  std::string report = fmt::format(
      "Compare: {} cameras against the ground truth ({} with intrinsics, {} with a "
      "pose{})",
      cameras.size(), with_intrinsics, with_pose,
      reference.empty() ? "" : ", relative to camera " + reference);
  if (with_intrinsics > 0 || with_pose > 0) {
    report += fmt::format(
        "; largest errors: focal length {:.1e} (relative), principal point {:.3f} px, "
        "rotation {:.4f} deg, translation {:.3f} mm",
        focal, centre, rot, trans);
  }
  if (!unknown_cameras.empty()) {
    report += "; not in the ground truth: " + JoinNames(unknown_cameras);
  }
  report += ".";
  if (tracking.has_results) report += " " + tracking.BriefReport();
  return report;
}

void CompareOptions::Check() const {
  if (!rig.empty() || !truth.empty()) {
    if (rig.empty() || truth.empty() || !session.empty()) {
      ThrowUsage("--rig and --truth go together, without a SESSION",
                 "hoikit compare --rig EST.yaml --truth GT.yaml");
    }
  } else if (session.empty()) {
    ThrowUsage("give a SESSION, or --rig EST.yaml --truth GT.yaml",
               "hoikit compare --help");
  }
}

CompareSummary CompareResults(const CompareOptions& options) {
  options.Check();
  if (!options.rig.empty()) return CompareRigFiles(options.rig, options.truth);
  const BoardRigFolder folder(options.session);
  if (Exists(folder.Description())) {
    // Where the folder's calibrate_command writes the estimate.
    const fs::path estimate = folder.root / "results" / "rig.yaml";
    if (!Exists(estimate)) {
      ThrowBadInput("nothing to compare: the folder has no results/rig.yaml",
                    {estimate.string()},
                    "make it first with the calibrate_command of " +
                        folder.Description().string() + " (hoikit calibrate --images ...)");
    }
    return CompareRigFiles(estimate, folder.TrueRig());
  }
  return CompareSession(options.session);
}

}  // namespace hoikit
