#include "hoikit/pipeline/handover_live_stage.h"

#include <chrono>
#include <fmt/format.h>
#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/core/median.h"
#include "hoikit/core/percentile.h"
#include "hoikit/interaction/box_depth.h"
#include "hoikit/io/handover/object_classes_csv.h"
#include "hoikit/pipeline/handover_live_depth.h"
#include "hoikit/pipeline/live_camera.h"

namespace hoikit {

void HandoverLiveOptions::Check() const {
  processing.Check();
  networks.Check();
  frames.Check();
}

namespace {

std::vector<std::optional<double>> ObjectDepths(const HandoverInput& input) {
  std::vector<std::optional<double>> depths;
  for (const ObjectObservation& o : input.objects) {
    std::optional<double> z;
    if (input.depth) {
      const DepthSummary d = DepthOfBox(*input.depth, o.box, BoxDepthOptions{});
      if (d.ok) z = d.median_m;
    }
    depths.push_back(z);
  }
  return depths;
}

}  // namespace

std::string HandoverLiveSummary::BriefReport() const {
  std::string classes;
  for (const auto& [name, n] : objects) {
    classes += fmt::format("{}{} {}", classes.empty() ? "" : ", ", n, name);
  }
  return fmt::format(
      "Handover on {}{}: {} frames ({} skipped), hands in {}, objects in {} ({}); gate "
      "hand-object on {} frames, box model run {} times, {} poses; latency median "
      "{:.1f} ms, 95th percentile {:.1f} ms; {:.1f} ms per frame.{}{}",
      source, camera_guessed ? " (camera model guessed: positions are rough)" : "",
      frames, skipped, frames_with_hands, frames_with_objects,
      classes.empty() ? "none" : classes, gated_frames, keypoint_runs, poses_ok,
      latency_median_ms, latency_p95_ms, frame_ms,
      with_depth ? fmt::format(" Depth: {} ok, {} missing, {} bad.", depth_ok, depth_missing,
                               depth_bad)
                 : std::string(),
      hand_network_runs + hand_network_failures > 0
          ? fmt::format(" Hand network: {} runs, {} failed.", hand_network_runs,
                        hand_network_failures)
          : std::string());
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
  summary.with_depth = !options.depth_dir.empty();
  std::error_code ec;
  if (summary.with_depth && !std::filesystem::is_directory(options.depth_dir, ec)) {
    ThrowBadInput("no such depth folder", {options.depth_dir.string()},
                  "--depth takes a folder of 16-bit PNGs in mm (docs/handover.md)");
  }
  std::optional<HandoverHandNetwork> hand_network;
  if (!options.hand_network_spec.empty()) {
    hand_network.emplace(options.hand_network_spec, options.hand_models);
  }
  const cv::Size size = frames->FrameSize();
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
    if (summary.with_depth) {
      AttachDepthFrame(LiveDepthPath(options.depth_dir, source.last_frame()), size.width,
                       size.height, &*in);
      summary.depth_ok += in->depth_status == "ok";
      summary.depth_missing += in->depth_status == "missing";
      if (in->depth_status == "bad") {
        ++summary.depth_bad;
        if (callbacks.on_warning) {
          callbacks.on_warning(in->depth_message + " (frame processed without depth)");
        }
      }
    }
    HandoverFrameResult r = processor.Process(*in, source);
    r.sequence = "live";
    std::optional<GatedHandNetworkResult> hand;
    if (hand_network) {
      try {
        hand = hand_network->Run(source.last_rgb(), *in, r, camera);
        summary.hand_network_runs += hand.has_value();
      } catch (const Error& e) {
        if (e.kind() != ErrorKind::kBadInput) throw;
        ++summary.hand_network_failures;
        if (callbacks.on_warning) {
          callbacks.on_warning(FormatError(e) + " (frame " + std::to_string(in->frame) +
                               ": no hand network result)");
        }
      }
    }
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
      callbacks.on_frame({r, *in, source.last_frame().name, latency_ms, ObjectDepths(*in),
                          hand ? &*hand : nullptr});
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
