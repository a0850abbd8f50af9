#include "hoikit/pipeline/handover_live_stage.h"

#include <chrono>
#include <fmt/format.h>
#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/core/median.h"
#include "hoikit/core/percentile.h"
#include "hoikit/io/handover/object_classes_csv.h"
#include "hoikit/pipeline/live_camera.h"

namespace hoikit {

void HandoverLiveOptions::Check() const {
  processing.Check();
  networks.Check();
  frames.Check();
}

std::string HandoverLiveSummary::BriefReport() const {
  std::string classes;
  for (const auto& [name, n] : objects) {
    classes += fmt::format("{}{} {}", classes.empty() ? "" : ", ", n, name);
  }
  return fmt::format(
      "Handover on {}{}: {} frames ({} skipped), hands in {}, objects in {} ({}); gate "
      "hand-object on {} frames, box model run {} times, {} poses; latency median "
      "{:.1f} ms, 95th percentile {:.1f} ms; {:.1f} ms per frame.",
      source, camera_guessed ? " (camera model guessed: positions are rough)" : "",
      frames, skipped, frames_with_hands, frames_with_objects,
      classes.empty() ? "none" : classes, gated_frames, keypoint_runs, poses_ok,
      latency_median_ms, latency_p95_ms, frame_ms);
}

HandoverLiveSummary RunHandoverLive(const FrameStreamInput& input,
                                    const HandoverLiveOptions& options,
                                    const HandoverLiveCallbacks& callbacks) {
  using Clock = std::chrono::steady_clock;
  options.Check();
  const ObjectClasses classes = options.objects_csv.empty()
                                    ? DefaultObjectClasses()
                                    : ReadObjectClassesCsv(options.objects_csv);
  std::unique_ptr<FrameStream> frames = OpenFrameStream(input, options.frames);
  HandoverLiveSummary summary;
  summary.source = input.Describe();
  summary.camera_guessed = options.camera_yaml.empty();
  const Camera camera = summary.camera_guessed
                            ? GuessLiveCamera(frames->FrameSize())
                            : ReadLiveCamera(options.camera_yaml, frames->FrameSize(),
                                             summary.source);
  NetworkFrameSource source(std::move(frames), classes, options.networks);
  HandoverProcessor processor(camera, classes, options.processing);
  std::vector<double> latencies;
  const Clock::time_point start = Clock::now();
  while (callbacks.stop == nullptr || !callbacks.stop->load()) {
    std::optional<HandoverInput> in;
    try {
      in = source.Next();
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::kBadInput) throw;
      ++summary.skipped;
      if (callbacks.on_warning) callbacks.on_warning(FormatError(e) + " (frame skipped)");
      continue;
    }
    if (!in) break;
    HandoverFrameResult r = processor.Process(*in, source);
    r.sequence = "live";
    const double latency_ms =
        std::chrono::duration<double, std::milli>(Clock::now() - source.last_frame().captured)
            .count();
    ++summary.frames;
    summary.frames_with_hands += !in->hands.empty();
    summary.frames_with_objects += !in->objects.empty();
    for (const ObjectObservation& o : in->objects) ++summary.objects[o.class_name];
    summary.gated_frames += r.gate.decision == GateDecision::kHandObject;
    if (r.pose && r.pose->pose.ok()) ++summary.poses_ok;
    latencies.push_back(latency_ms);
    if (callbacks.on_frame) {
      callbacks.on_frame({r, *in, source.last_frame().name, latency_ms});
    }
  }
  summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  summary.keypoint_runs = source.keypoint_runs();
  if (summary.frames > 0) {
    summary.frame_ms = 1e3 * summary.seconds / summary.frames;
    summary.latency_median_ms = Median(latencies);
    summary.latency_p95_ms = Percentile(latencies, 95);
  }
  return summary;
}

}  // namespace hoikit
