// hoikit hands detect: 21 hand keypoints per hand in images, image folders, videos, a
// live camera or every camera of a capture session, with MediaPipe's palm detector
// and landmark model, written as hoikit's keypoint JSON lines
// (pipeline/hands_detect_stage.h).
#include <cstdio>
#include <memory>
#include <string>

#include "command.h"
#include "common.h"
#include "option_checks.h"
#include "stop_signal.h"
#include "hoikit/core/error.h"
#include "hoikit/core/logging.h"
#include "hoikit/io/hands/keypoints_jsonl.h"
#include "hoikit/pipeline/hands_detect_stage.h"
#include "hoikit/report/hands_report.h"

namespace hoikit::cli {
namespace {

struct DetectArgs {
  std::string session, image, images, video, out, draw, models, model = "full";
  std::string camera_name = "cam0";
  int camera = -1;
  int max_hands = 2;
  long max_frames = 0;
  bool mirrored = false, no_track = false, json = false;
  double min_detection = 0.5, min_presence = 0.5;
};


int RunDetect(const DetectArgs& args) {
  const int sources = !args.image.empty() + !args.images.empty() + !args.video.empty() +
                      (args.camera >= 0) + !args.session.empty();
  if (sources != 1) {
    ThrowUsage("give exactly one of SESSION, --image, --images, --video, --camera");
  }
  if (!args.session.empty() && !args.out.empty()) {
    ThrowUsage(
        "--out is not used with SESSION (it writes SESSION/keypoints/<camera>.jsonl)");
  }
  using Kind = HandsDetectInput::Kind;
  HandsDetectInput input;
  if (!args.session.empty()) {
    input = {Kind::kSession, args.session};
  } else if (!args.image.empty()) {
    input = {Kind::kImage, args.image};
  } else if (!args.images.empty()) {
    input = {Kind::kImages, args.images};
  } else if (!args.video.empty()) {
    input = {Kind::kVideo, args.video};
  } else {
    input = {Kind::kCamera, {}, args.camera};
  }
  HandsDetectOptions options;
  options.tracker.complexity =
      args.model == "lite" ? ModelComplexity::kLite : ModelComplexity::kFull;
  options.tracker.models_dir = args.models;
  options.tracker.max_hands = args.max_hands;
  options.tracker.min_detection_score = args.min_detection;
  options.tracker.min_presence = args.min_presence;
  options.tracker.mirrored = args.mirrored;
  options.track_streams = !args.no_track;
  options.camera_name = args.camera_name;
  options.max_frames = args.max_frames;
  options.out = args.out;
  options.draw = args.draw;
  HandsDetectCallbacks callbacks;
  // Keypoints on stdout line by line, flushed, so that they can be read as they come.
  callbacks.on_frame = [](const KeypointFrame& frame, bool timed) {
    std::fputs((KeypointFrameToJson(frame, timed) + "\n").c_str(), stdout);
    std::fflush(stdout);
  };
  callbacks.on_unreadable = LogUnreadableImage;
  callbacks.stop = &StopOnInterrupt();
  const HandsDetectSummary summary = DetectHands(input, options, callbacks);
  // With the keypoints on stdout, the summary goes to stderr.
  FILE* where = summary.lines_to_callback ? stderr : stdout;
  if (args.json) {
    std::fprintf(where, "%s\n", HandsDetectJson(summary).dump().c_str());
  } else if (!IsQuiet() || !summary.lines_to_callback) {
    PrintHandsDetect(summary, where);
  }
  return summary.AllUnreadable() ? 3 : 0;
}

}  // namespace

void AddHandsDetect(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "detect", "21 hand keypoints per hand in images, videos, a camera or a session");
  auto a = std::make_shared<DetectArgs>();
  sub->add_option("SESSION", a->session,
                  "Capture session: every camera's capture images; writes "
                  "SESSION/keypoints/<camera>.jsonl");
  sub->add_option("--image", a->image, "One image file");
  sub->add_option("--images", a->images, "A folder of images (each a separate scene)");
  sub->add_option("--video", a->video,
                  "A video file (hands tracked from frame to frame)");
  sub->add_option("--camera", a->camera, "A live camera by index (Ctrl-C stops)")
      ->check(AtLeast(0));
  sub->add_option("--out", a->out,
                  "Keypoint JSON lines (docs/formats.md); '-' or none = stdout");
  sub->add_option("--draw", a->draw, "Folder for drawings of the detections (PNG)");
  sub->add_option("--model", a->model, "full (more accurate) or lite (faster)")
      ->check(CLI::IsMember({"full", "lite"}));
  sub->add_option("--models", a->models,
                  "Folder of the converted models (default: build tree)");
  sub->add_option("--max-hands", a->max_hands, "At most this many hands per frame")
      ->check(AtLeast(1))
      ->capture_default_str();
  sub->add_option("--min-detection", a->min_detection, "Palm probability for a new hand")
      ->check(Between(0, 1))
      ->capture_default_str();
  sub->add_option("--min-presence", a->min_presence,
                  "Presence probability to keep a hand")
      ->check(Between(0, 1))
      ->capture_default_str();
  sub->add_option("--camera-name", a->camera_name, "The \"camera\" of the JSON lines");
  sub->add_option("--max-frames", a->max_frames,
                  "Stop a video or camera after N frames (0: no limit)")
      ->check(AtLeast(0))
      ->capture_default_str();
  sub->add_flag("--mirrored", a->mirrored,
                "Input is a mirrored (selfie) view: sides swap");
  sub->add_flag("--no-track", a->no_track, "Video: detect palms on every frame");
  sub->add_flag("--json", a->json,
                "JSON summary (on stderr when keypoints go to stdout)");
  sub->callback([action, a] { *action = [a] { return RunDetect(*a); }; });
}

}  // namespace hoikit::cli
