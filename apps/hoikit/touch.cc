// hoikit touch: floating touch live (seed 000 end to end) — frames from a camera, a
// video file or an image folder, MediaPipe's hand detector, hoikit's palm ranging and
// the touch events in one process; a JSON line per frame with its latency (capture →
// event) on stdout, the summary (latency median and 95th percentile, per-stage cost)
// on stderr (pipeline/touch_stage.h; docs/ranging.md "Live touch").
#include <cstdio>
#include <memory>
#include <string>

#include "command.h"
#include "common.h"
#include "frame_source_options.h"
#include "option_checks.h"
#include "stop_signal.h"
#include "hoikit/core/error.h"
#include "hoikit/pipeline/touch_stage.h"
#include "hoikit/report/touch_report.h"

namespace hoikit::cli {
namespace {

struct TouchArgs {
  std::string video, images, camera_model, calibration, models, model = "full";
  std::string ranging = "hoikit";
  int camera = -1;
  bool json = false, no_filter = false, no_prefetch = false;
  TouchStageOptions options;
  CommonFlags common;
};


int Run(TouchArgs& a) {
  ApplyCommonFlags(a.common);
  const int sources = !a.video.empty() + !a.images.empty() + (a.camera >= 0);
  if (sources != 1) ThrowUsage("give exactly one of --camera N, --video F, --images DIR");
  const FrameStreamInput input = ChooseFrameSource(a.video, a.images, a.camera);
  TouchStageOptions& o = a.options;
  o.tracker.complexity = a.model == "lite" ? ModelComplexity::kLite : ModelComplexity::kFull;
  o.tracker.models_dir = a.models;
  o.ranging.paper_model = a.ranging == "hoikit" ? 0 : a.ranging[5] - '0';
  o.ranging.filter_distances = !a.no_filter;
  o.frames.prefetch = !a.no_prefetch;
  TouchStageCallbacks callbacks;
  const std::string ranging_model = o.ranging.ModelName();
  callbacks.on_frame = [&](const TouchFrame& frame) {
    std::fputs((TouchFrameJson(frame, ranging_model).dump() + "\n").c_str(), stdout);
    std::fflush(stdout);
  };
  callbacks.on_skipped_frame = [&](const Error& e) {
    if (!a.common.quiet) std::fprintf(stderr, "hoikit touch: %s; frame skipped\n", e.what());
  };
  callbacks.stop = &StopOnInterrupt();
  const TouchStageSummary summary =
      hoikit::RunTouch(input, a.camera_model, a.calibration, o, callbacks);
  if (a.json) {
    std::fprintf(stderr, "%s\n", TouchSummaryJson(summary).dump().c_str());
  } else if (!a.common.quiet) {
    PrintTouch(summary, stderr);
  }
  return 0;
}

}  // namespace

int RunTouch(int argc, char** argv) {
  CLI::App app(
      "Floating touch live: hand detector, palm distance and touch events per frame, "
      "with the latency from capture to event",
      "hoikit touch");
  auto a = std::make_shared<TouchArgs>();
  AddCommonFlags(app, &a->common);
  TouchStageOptions& o = a->options;
  app.add_option("--camera", a->camera,
                 "A live camera by index (/dev/videoN; Ctrl-C stops)")
      ->check(AtLeast(0));
  app.add_option("--video", a->video,
                 "A video file (any OpenCV reads; MJPG .avi always), read as fast as "
                 "the detector goes; times from the container");
  app.add_option("--images", a->images,
                 "A folder of images, frames in name order (png, jpg, tif, bmp)");
  app.add_option("--camera-model", a->camera_model,
                 "Intrinsics YAML of the camera (hoikit calibrate); its image size must "
                 "be the frames'")
      ->required();
  app.add_option("--calibration", a->calibration,
                 "Ranging calibration JSON of the subject (hoikit range calibrate; "
                 "default: the average hand)");
  app.add_option("--model", a->model, "Hand landmark model: full (more accurate) or lite (faster)")
      ->check(CLI::IsMember({"full", "lite"}))
      ->capture_default_str();
  app.add_option("--models", a->models,
                 "Folder of the converted models (default: the build tree's models/)");
  app.add_option("--ranging", a->ranging,
                 "hoikit (palm PnP) or model1..model4 (the floating-touch paper's models, "
                 "docs/ranging.md)")
      ->check(CLI::IsMember({"hoikit", "model1", "model2", "model3", "model4"}))
      ->capture_default_str();
  app.add_option("--max-hands", o.tracker.max_hands,
                 "Hands tracked per frame (the touch follows the best one; each costs a "
                 "landmark run)")
      ->check(AtLeast(1))
      ->capture_default_str();
  app.add_option("--min-detection", o.tracker.min_detection_score,
                 "Palm probability for a new hand, 0-1")
      ->check(Between(0, 1))
      ->capture_default_str();
  app.add_option("--min-presence", o.tracker.min_presence,
                 "Presence probability to keep tracking a hand, 0-1")
      ->check(Between(0, 1))
      ->capture_default_str();
  app.add_option("--search-interval", o.tracker.search_interval,
                 "With fewer hands tracked than --max-hands, look for new ones every N "
                 "frames (1: every frame)")
      ->check(AtLeast(1))
      ->capture_default_str();
  app.add_flag("--mirrored", o.tracker.mirrored, "Input is a mirrored (selfie) view: sides swap");
  app.add_option("--hover", o.ranging.touch.hover_distance, "Hover below this distance, metres")
      ->check(Above(0))
      ->capture_default_str();
  app.add_option("--press", o.ranging.touch.press_distance, "Press below this distance, metres")
      ->check(Above(0))
      ->capture_default_str();
  app.add_option("--release", o.ranging.touch.release_distance,
                 "Release above this distance, metres (> --press: hysteresis)")
      ->check(Above(0))
      ->capture_default_str();
  app.add_option("--min-cutoff", o.ranging.filter.min_cutoff,
                 "One-Euro filter cutoff at rest, Hz")
      ->check(Above(0))
      ->capture_default_str();
  app.add_option("--beta", o.ranging.filter.beta,
                 "One-Euro filter speed coefficient: cutoff increase in Hz per m/s (1/m)")
      ->check(AtLeast(0))
      ->capture_default_str();
  app.add_flag("--no-filter", a->no_filter, "Raw per-frame distances (no One-Euro filter)");
  app.add_option("--max-frames", o.frames.max_frames, "Stop after N frames (0: no limit)")
      ->check(AtLeast(0))
      ->capture_default_str();
  app.add_option("--images-fps", o.frames.images_fps,
                 "The frame rate an image folder stands for (its frames' times), frames/s")
      ->check(Above(0))
      ->capture_default_str();
  app.add_flag("--no-prefetch", a->no_prefetch,
               "Decode each frame when it is needed instead of on a second thread ahead");
  app.add_flag("--json", a->json, "The summary as JSON (on stderr, after the lines)");
  return RunGuarded(app, argc, argv, [a] { return Run(*a); });
}

}  // namespace hoikit::cli
