#include "hoikit/pipeline/locate_stage.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"
#include "hoikit/core/progress.h"
#include "hoikit/io/calibration/corners_csv.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/calibration/marker_map_csv.h"
#include "hoikit/io/calibration/marker_residuals_csv.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/session/session.h"
#include "hoikit/pipeline/calibrate_stage.h"
#include "hoikit/pipeline/capture_images.h"
#include "hoikit/pipeline/stage_clock.h"
#include "hoikit/pipeline/summary_text.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

// Ids of the moving bodies' markers (object, fingertips), when their maps exist.
std::set<int> OtherBodyIds(const SessionLayout& layout) {
  std::set<int> ids;
  for (const fs::path& path : {layout.ObjectMarkers(), layout.FingertipMarkers()}) {
    std::error_code ec;
    if (!fs::exists(path, ec)) continue;
    for (const Marker& m : ReadMarkerMapCsv(path)) ids.insert(m.id);
  }
  return ids;
}

ReprojectionStats ToReprojectionStats(const CameraExtrinsics& e) {
  ReprojectionStats stats = ToReprojectionStats(e.stats);
  stats.num_markers = e.num_markers;
  return stats;
}

}  // namespace

void LocateOptions::Check() const {
  extrinsics.Check();
  aruco.Check();
}

int LocateSummary::NumFailed() const {
  return static_cast<int>(
      std::count_if(cameras.begin(), cameras.end(), [](const auto& c) { return !c.ok; }));
}

std::string LocateSummary::BriefReport() const {
  CameraTally tally;
  int markers = 0;
  for (const CameraLocateResult& c : cameras) {
    if (!c.ok) {
      tally.AddFailed(c.name, c.failure);
      continue;
    }
    tally.AddOk(c.extrinsics.stats.mean_px);
    markers += c.extrinsics.num_markers;
  }
  std::string report =
      fmt::format("Locate: {} of {} cameras located", tally.ok, cameras.size());
  if (tally.ok > 0) {
    report += fmt::format(" from {} markers, mean reprojection error {}", markers,
                          tally.Range("px"));
  }
  report += tally.FailedClause();
  if (!output.empty()) report += "; wrote " + output.string();
  if (!marker_residuals.empty()) report += " and " + marker_residuals.string();
  return report + fmt::format("; {:.2f} s (detection {:.2f} s, solve {:.2f} s).", seconds,
                              detect_s, solve_s);
}

LocateSummary LocateSession(const fs::path& session, const LocateOptions& options_in) {
  const auto start = std::chrono::steady_clock::now();
  const SessionLayout layout(session);
  const SessionSpec spec = ReadSessionSpec(layout.SessionYaml());
  LocateOptions options = options_in;
  options.aruco.dictionary = spec.aruco_dictionary;
  options.Check();
  const MarkerMap box = ReadMarkerMapCsv(layout.BoxMarkers());
  const std::set<int> other_ids = OtherBodyIds(layout);
  RequireCaptureImages(layout, spec.num_steps, spec.cameras);

  LocateSummary summary;
  const std::size_t num_cameras = spec.cameras.size();
  summary.cameras.resize(num_cameras);
  std::vector<Intrinsics> intrinsics(num_cameras);
  std::vector<bool> have_intrinsics(num_cameras, false);
  for (std::size_t c = 0; c < num_cameras; ++c) {
    summary.cameras[c].name = spec.cameras[c];
    const fs::path path = layout.Results().Intrinsics(spec.cameras[c]);
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      summary.cameras[c].failure =
          "no intrinsics (" + path.string() + "); run `hoikit calibrate` first";
      continue;
    }
    intrinsics[c] = ReadIntrinsicsYaml(path);
    have_intrinsics[c] = true;
  }

  // Detection, parallel over every (camera, step) image.
  std::vector<CameraMarkerViews> views(num_cameras);
  std::vector<CaptureImageRecord> records(num_cameras * spec.num_steps);
  for (std::size_t c = 0; c < num_cameras; ++c) {
    views[c].name = spec.cameras[c];
    views[c].camera = intrinsics[c].camera;
    views[c].images.resize(spec.num_steps);
  }
  {
    Progress progress("markers", num_cameras * spec.num_steps);
    ParallelFor(0, num_cameras * spec.num_steps, [&](std::size_t j) {
      const std::size_t c = j / spec.num_steps;
      const int step = static_cast<int>(j % spec.num_steps);
      progress.Tick();
      if (!have_intrinsics[c]) return;
      const cv::Mat gray =
          ReadCaptureImage(layout.CaptureImage(step, spec.cameras[c]), spec.cameras[c],
                           views[c].camera, &records[j]);
      if (gray.empty()) return;
      // The calibrated camera lets the corner refinement fit the marker sides as
      // straight lines in undistorted coordinates (marker_edge_refinement.h).
      views[c].images[step] = DetectArucoMarkers(gray, options.aruco, &views[c].camera);
    });
  }
  summary.detect_s = SecondsSince(start);
  summary.warnings = CaptureImageWarnings(records, spec, layout);

  std::vector<CameraMarkerViews> to_locate;
  std::vector<std::size_t> index;
  for (std::size_t c = 0; c < num_cameras; ++c) {
    CameraLocateResult& result = summary.cameras[c];
    int used = 0;
    for (int step = 0; step < spec.num_steps; ++step) {
      if (!have_intrinsics[c]) break;
      const CaptureImageRecord& record = records[c * spec.num_steps + step];
      if (!record.skipped.empty()) {
        result.unreadable.push_back(record.path);
        continue;
      }
      ++used;
      std::vector<MarkerCornerPx> corners;
      auto& detections = views[c].images[step];
      for (const MarkerDetection& d : detections) {
        for (int k = 0; k < 4; ++k) corners.push_back({d.id, k, d.corners_px[k]});
      }
      WriteMarkerCornersCsv(layout.root / "results" / "capture" / StepName(step) /
                                (spec.cameras[c] + ".csv"),
                            corners);
      const auto moving =
          std::remove_if(detections.begin(), detections.end(), [&](const auto& d) {
            return other_ids.count(d.id) > 0 && !box.Contains(d.id);
          });
      result.other_body_detections += static_cast<int>(detections.end() - moving);
      detections.erase(moving, detections.end());
    }
    if (!have_intrinsics[c]) continue;
    if (used == 0) {
      result.failure = "none of its " + std::to_string(spec.num_steps) +
                       " capture images could be used (see the warnings)";
      continue;
    }
    to_locate.push_back(views[c]);
    index.push_back(c);
  }
  const auto solve_start = std::chrono::steady_clock::now();
  const ExtrinsicsSummary located = LocateCameras(to_locate, box, options.extrinsics);
  summary.solve_s = SecondsSince(solve_start);

  RigFile rig;
  rig.frame = "box";
  for (std::size_t i = 0; i < index.size(); ++i) {
    CameraLocateResult& result = summary.cameras[index[i]];
    result.extrinsics = located.cameras[i];
    result.ok = result.extrinsics.ok;
    result.failure = result.extrinsics.failure;
    if (!result.ok) continue;
    rig.rig.cameras.push_back(
        {result.name, intrinsics[index[i]].camera, result.extrinsics.cam_from_box});
    if (intrinsics[index[i]].stats)
      rig.calibration[result.name] = *intrinsics[index[i]].stats;
    rig.locate[result.name] = ToReprojectionStats(result.extrinsics);
  }
  if (!rig.rig.cameras.empty()) {
    summary.output = layout.Results().Rig();
    WriteRigYaml(summary.output, rig);
    std::vector<MarkerResidualsRow> residuals;
    for (const CameraLocateResult& result : summary.cameras) {
      if (!result.ok) continue;
      for (const MarkerResiduals& m : result.extrinsics.markers) {
        residuals.push_back({result.name, m});
      }
    }
    summary.marker_residuals = MarkerResidualsCsvPath(layout.Results().dir);
    WriteMarkerResidualsCsv(summary.marker_residuals, residuals);
  }
  summary.seconds = SecondsSince(start);
  return summary;
}

}  // namespace hoikit
