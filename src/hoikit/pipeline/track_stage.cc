#include "hoikit/pipeline/track_stage.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"
#include "hoikit/core/progress.h"
#include "hoikit/io/calibration/marker_map_csv.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/session/session.h"
#include "hoikit/pipeline/capture_images.h"
#include "hoikit/pipeline/image_heap.h"
#include "hoikit/pipeline/stage_clock.h"
#include "hoikit/pipeline/track_outputs.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

void RefuseSharedIds(const MarkerMap& object, const MarkerMap& fingertips,
                     const SessionLayout& layout) {
  std::string shared;
  for (const Marker& m : fingertips) {
    if (object.Contains(m.id))
      shared += (shared.empty() ? "" : ", ") + std::to_string(m.id);
  }
  if (!shared.empty()) {
    ThrowBadInput("marker ids " + shared + " are used by both " +
                      layout.ObjectMarkers().string() + " and this map",
                  {layout.FingertipMarkers().string()},
                  "every marker of the object and the fingertips needs its own id");
  }
}

// The fingertips session.yaml lists and the parts of markers/fingertips.csv must be
// the same names: a part it does not list would never be tracked, a fingertip without
// markers never seen.
void RequireSameFingers(const std::vector<std::string>& listed, const MarkerMap& markers,
                        const SessionLayout& layout) {
  const std::vector<std::string> parts = markers.Parts();
  const auto names = [](const std::vector<std::string>& v) {
    std::string out;
    for (const std::string& n : v) out += (out.empty() ? "" : ", ") + n;
    return out;
  };
  for (const std::string& part : parts) {
    if (std::find(listed.begin(), listed.end(), part) == listed.end()) {
      ThrowBadInput("part '" + part + "' is not a fingertip of " +
                        layout.SessionYaml().string() + " (" + names(listed) + ")",
                    {layout.FingertipMarkers().string(), 0, "part"},
                    "name the parts as session.yaml's fingertips, or list it there");
    }
  }
  for (const std::string& finger : listed) {
    if (std::find(parts.begin(), parts.end(), finger) == parts.end()) {
      ThrowBadInput("fingertip '" + finger + "' has no markers in " +
                        layout.FingertipMarkers().string() + " (its parts: " +
                        names(parts) + ")",
                    {layout.SessionYaml().string(), 0, "fingertips"});
    }
  }
}

}  // namespace

void TrackStageOptions::Check() const {
  track.Check();
  aruco.Check();
  region_search.Check();
  contact.Check();
}

int TrackStageSummary::NumStepsWithoutObjectPose() const {
  return std::max(0, steps_total - result.ObjectStepsTracked());
}

std::string TrackStageSummary::BriefReport() const {
  int single_view = 0;
  for (const StepTrack& s : result.steps) single_view += s.object.single_view();
  std::string report =
      fmt::format("Track: the object posed at {} of {} steps ({} single-view)",
                  result.ObjectStepsTracked(), steps_total, single_view);
  for (std::size_t f = 0; f < fingers.size(); ++f) {
    report += fmt::format(", {} at {}", fingers[f], result.FingerStepsTracked(f));
  }
  report += fmt::format("; {} markers detected ({} image{} searched whole)", detections,
                        whole_image_searches, whole_image_searches == 1 ? "" : "s");
  if (!missing_images.empty()) {
    report += fmt::format(", {} image{} missing", missing_images.size(),
                          missing_images.size() == 1 ? "" : "s");
  }
  if (!not_in_rig.empty()) {
    report += fmt::format(", {} camera{} not in the rig", not_in_rig.size(),
                          not_in_rig.size() == 1 ? "" : "s");
  }
  if (!tables.empty()) {
    report += fmt::format("; object reprojection RMS {:.3f} px",
                          tables[0].overall().stats.rms_px);
  }
  return report + fmt::format(
                      "; {:.2f} s (detection {:.2f} s, solve {:.2f} s, write "
                      "{:.2f} s).",
                      seconds, detect_s, solve_s, write_s);
}

TrackStageSummary TrackSession(const fs::path& session,
                               const TrackStageOptions& options_in) {
  const auto start = std::chrono::steady_clock::now();
  RetainFreedImageMemory();  // 80 detectMarkers calls (image_heap.h)
  const SessionLayout layout(session);
  const SessionSpec spec = ReadSessionSpec(layout.SessionYaml());
  TrackStageOptions options = options_in;
  options.aruco.dictionary = spec.aruco_dictionary;
  options.Check();

  TrackStageSummary summary;
  summary.rig = options.rig.empty() ? layout.Results().Rig() : options.rig;
  std::error_code ec;
  if (!fs::exists(summary.rig, ec)) {
    ThrowBadInput("no rig file", {summary.rig.string()},
                  "run `hoikit calibrate` and `hoikit locate` first, or pass --rig");
  }
  TrackInput input;
  input.rig = ReadRigYaml(summary.rig).rig;
  input.object_markers = ReadMarkerMapCsv(layout.ObjectMarkers());
  input.fingertip_markers = ReadMarkerMapCsv(layout.FingertipMarkers());
  RefuseSharedIds(input.object_markers, input.fingertip_markers, layout);
  if (!spec.fingertips.empty()) {
    RequireSameFingers(spec.fingertips, input.fingertip_markers, layout);
  }
  input.fingers =
      spec.fingertips.empty() ? input.fingertip_markers.Parts() : spec.fingertips;
  input.step_rotation_rad = spec.step_rotation_rad;
  summary.cameras = input.rig.Names();
  summary.fingers = input.fingers;
  summary.steps_total = spec.num_steps;
  for (const std::string& name : spec.cameras) {
    if (input.rig.Find(name) == nullptr) summary.not_in_rig.push_back(name);
  }
  RequireCaptureImages(layout, spec.num_steps, summary.cameras);

  // Detection, parallel over the cameras, each camera's steps in order: each image is
  // searched where the previous step's markers of interest were, the whole image when
  // that may miss one (detect/marker_region_search.h).
  const std::size_t num_cameras = input.rig.cameras.size();
  const std::size_t num_steps = static_cast<std::size_t>(spec.num_steps);
  input.steps.resize(num_steps);
  for (std::size_t s = 0; s < num_steps; ++s) {
    input.steps[s].step = static_cast<int>(s);
    input.steps[s].cameras.resize(num_cameras);
  }
  std::vector<std::vector<int>> bodies(1 + input.fingers.size());
  for (const Marker& m : input.object_markers) bodies[0].push_back(m.id);
  for (std::size_t f = 0; f < input.fingers.size(); ++f) {
    for (const Marker& m : input.fingertip_markers.Part(input.fingers[f])) {
      bodies[1 + f].push_back(m.id);
    }
  }
  std::vector<CaptureImageRecord> records(num_steps * num_cameras);
  std::vector<int> whole_image_searches(num_cameras, 0);
  {
    Progress progress("track markers", num_steps * num_cameras);
    ParallelFor(0, num_cameras, [&](std::size_t c) {
      const RigCamera& camera = input.rig.cameras[c];
      std::vector<MarkerDetection> previous;  // this camera's previous step's
      for (std::size_t s = 0; s < num_steps; ++s) {
        progress.Tick();
        const fs::path path = layout.CaptureImage(static_cast<int>(s), camera.name);
        const cv::Mat gray = ReadCaptureImage(path, camera.name, camera.camera,
                                              &records[s * num_cameras + c]);
        if (gray.empty()) {
          previous.clear();  // the next image is searched whole
          continue;
        }
        // With the camera, the marker sides are fitted as straight lines in
        // undistorted coordinates (marker_edge_refinement.h).
        MarkerRegionSearch search = DetectArucoMarkersNear(
            gray, previous, bodies, options.region_search, options.aruco, &camera.camera);
        whole_image_searches[c] += search.whole_image;
        previous = search.markers;
        input.steps[s].cameras[c] = std::move(search.markers);
      }
    });
  }
  for (int n : whole_image_searches) summary.whole_image_searches += n;
  for (std::size_t s = 0; s < num_steps; ++s) {
    for (std::size_t c = 0; c < num_cameras; ++c) {
      const auto& detections = input.steps[s].cameras[c];
      if (!detections.has_value()) {
        summary.missing_images.push_back(
            layout.CaptureImage(static_cast<int>(s), input.rig.cameras[c].name).string());
      } else {
        summary.detections += static_cast<int>(detections->size());
      }
    }
  }
  summary.detect_s = SecondsSince(start);
  summary.warnings = CaptureImageWarnings(records, spec, layout);
  if (NumUsedImages(records) == 0) {
    ThrowBadInput(
        "none of the " + std::to_string(records.size()) +
            " capture images of the rig's cameras could be used: " +
            records.front().path + ": " + records.front().skipped,
        {layout.CaptureDir().string()},
        "check the images against the rig's image sizes (" + summary.rig.string() + ")");
  }

  const auto solve_start = std::chrono::steady_clock::now();
  summary.result = TrackSequence(input, options.track);
  summary.tables = MakeTrackTables(summary.result, summary.cameras, summary.fingers);
  for (std::size_t f = 0; f < input.fingers.size(); ++f) {
    const Eigen::Vector3d contact_in_finger =
        ContactInFinger(input.fingertip_markers.Part(input.fingers[f]), options.contact);
    for (const StepTrack& step : summary.result.steps) {
      const Rigid3d* pose =
          FingerPoseToWrite(summary.result, step, f, options.rigid_grasp_poses);
      if (pose == nullptr) continue;
      summary.contacts.push_back(MakeContact(step.step, input.fingers[f], *pose,
                                             contact_in_finger, options.contact));
    }
  }
  summary.solve_s = SecondsSince(solve_start);

  const auto write_start = std::chrono::steady_clock::now();
  WriteTrackOutputs(layout, input, options.rigid_grasp_poses, &summary);
  summary.write_s = SecondsSince(write_start);
  summary.seconds = SecondsSince(start);
  WriteTrackSummaryJson(TrackSummaryPath(layout), summary);  // last, with the timing
  return summary;
}

}  // namespace hoikit
