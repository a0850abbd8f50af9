#include "hoikit/pipeline/touch_stage.h"

#include <chrono>
#include <fmt/format.h>
#include <optional>
#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/core/median.h"
#include "hoikit/core/percentile.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/ranging/ranging_calibration_json.h"
#include "hoikit/pipeline/frame_ranger.h"
#include "hoikit/pipeline/live_camera.h"

namespace hoikit {

void TouchStageOptions::Check() const {
  tracker.Check();
  ranging.Check();
  frames.Check();
}

std::string TouchStageSummary::BriefReport() const {
  return fmt::format(
      "Touch on {} ({} model, {} ranging): {} frames, {} with a hand, {} with a "
      "distance, {} skipped; palm detector on {} frames. Latency capture to event: "
      "median {:.1f} ms, 95th percentile {:.1f} ms, max {:.1f} ms. Per frame {:.1f} ms: "
      "waiting for a frame {:.2f}, detector {:.1f}, ranging and events {:.3f}, output "
      "{:.3f}.",
      source, model, ranging_model, frames, frames_with_hand, ranged, skipped,
      palm_detector_runs, latency_median_ms, latency_p95_ms, latency_max_ms, frame_ms,
      wait_ms, detect_ms, range_ms, output_ms);
}

namespace {

using Clock = std::chrono::steady_clock;

double MsBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

TouchStageSummary RunTouch(const FrameStreamInput& input,
                           const std::filesystem::path& camera_yaml,
                           const std::filesystem::path& calibration,
                           const TouchStageOptions& options,
                           const TouchStageCallbacks& callbacks) {
  options.Check();
  // The files first (quick to check), then the frames, then the models.
  ReadIntrinsicsYaml(camera_yaml);
  RangingCalibrationFile cal;
  if (!calibration.empty()) cal = ReadRangingCalibration(calibration);
  std::unique_ptr<FrameStream> frames = OpenFrameStream(input, options.frames);
  const Camera camera = ReadLiveCamera(camera_yaml, frames->FrameSize(), input.Describe());
  FrameRanger ranger(camera, cal, options.ranging);
  HandTrackerOptions tracker_options = options.tracker;
  tracker_options.track = true;  // every source is a sequence of frames
  HandTracker tracker(tracker_options);

  TouchStageSummary summary;
  summary.source = input.Describe();
  summary.model = std::string(ModelComplexityName(tracker_options.complexity));
  summary.ranging_model = options.ranging.ModelName();
  std::vector<double> latencies;
  double wait = 0, detect = 0, range = 0, output = 0;
  const Clock::time_point start = Clock::now();
  while (callbacks.stop == nullptr || !callbacks.stop->load()) {
    const Clock::time_point t0 = Clock::now();
    std::optional<StreamFrame> frame;
    try {
      frame = frames->Next();
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::kBadInput) throw;  // a camera that stopped
      ++summary.skipped;
      if (callbacks.on_skipped_frame) callbacks.on_skipped_frame(e);
      continue;
    }
    if (!frame) break;
    const Clock::time_point t1 = Clock::now();
    KeypointFrame keypoints;
    keypoints.frame = frame->index;
    keypoints.t = frame->t;
    keypoints.hands = tracker.Process(frame->bgr);
    const Clock::time_point t2 = Clock::now();
    TouchFrame out;
    out.ranged = ranger.Range(keypoints);
    const Clock::time_point t3 = Clock::now();
    out.image = frame->name;
    out.latency_ms = MsBetween(frame->captured, t3);
    out.detect_ms = MsBetween(t1, t2);
    out.ran_palm_detector = tracker.last_frame_stats().ran_palm_detector;
    if (callbacks.on_frame) callbacks.on_frame(out);
    const Clock::time_point t4 = Clock::now();

    ++summary.frames;
    summary.frames_with_hand += out.ranged.has_hand;
    summary.ranged += out.ranged.distance.has_value();
    summary.palm_detector_runs += out.ran_palm_detector;
    summary.landmark_runs += tracker.last_frame_stats().landmark_runs;
    latencies.push_back(out.latency_ms);
    wait += MsBetween(t0, t1);
    detect += out.detect_ms;
    range += MsBetween(t2, t3);
    output += MsBetween(t3, t4);
  }
  summary.seconds = MsBetween(start, Clock::now()) / 1000.0;
  if (summary.frames > 0) {
    const double n = static_cast<double>(summary.frames);
    summary.frame_ms = 1000.0 * summary.seconds / n;
    summary.wait_ms = wait / n;
    summary.detect_ms = detect / n;
    summary.range_ms = range / n;
    summary.output_ms = output / n;
    summary.latency_median_ms = Median(latencies);
    summary.latency_p95_ms = Percentile(latencies, 95);
    summary.latency_max_ms = Percentile(latencies, 100);
  }
  return summary;
}

}  // namespace hoikit
