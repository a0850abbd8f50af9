// hoikit hands detect: 21 hand keypoints per hand in images, image folders, videos, a
// live camera or every camera of a capture session, with MediaPipe's palm detector
// and landmark model (detect/), written as hoikit's keypoint JSON lines.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "commands.h"
#include "common.h"
#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/core/logging.h"
#include "hoikit/core/parallel.h"
#include "hoikit/core/progress.h"
#include "hoikit/detect/draw_hands.h"
#include "hoikit/detect/hand_tracker.h"
#include "hoikit/io/hands/keypoints_jsonl.h"
#include "hoikit/io/session/session.h"

namespace hoikit::cli {
namespace {

namespace fs = std::filesystem;

struct DetectArgs {
  std::string session, image, images, video, out, draw, models, model = "full";
  std::string camera_name = "cam0";
  int camera = -1;
  int max_hands = 2;
  long max_frames = 0;
  bool mirrored = false, no_track = false, json = false;
  double min_detection = 0.5, min_presence = 0.5;
};

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop = true; }

// One input frame of any source.
struct Frame {
  cv::Mat bgr;
  KeypointFrame keypoints;  // frame, camera, t filled by the source
  std::string draw_name;    // file name of its drawing
};

// Where results go: stdout line by line, or a file written atomically at the end.
class LineSink {
 public:
  explicit LineSink(std::string path) : path_(std::move(path)) {}
  bool to_stdout() const { return path_.empty() || path_ == "-"; }
  void Add(const std::string& line) {
    if (to_stdout()) {
      std::fputs((line + "\n").c_str(), stdout);
      std::fflush(stdout);
    } else {
      text_ += line + "\n";
    }
  }
  void Finish() const {
    if (!to_stdout()) WriteFileAtomic(path_, text_);
  }

 private:
  std::string path_;
  std::string text_;
};

struct Totals {
  long frames = 0, frames_with_hands = 0, hands = 0, palm_runs = 0, landmark_runs = 0;
  std::vector<std::string> unreadable;
  double seconds = 0.0;  // detector time
};

bool IsImageFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" ||
         ext == ".tif" || ext == ".tiff" || ext == ".ppm" || ext == ".pgm" ||
         ext == ".webp";
}

// Runs the tracker on one frame and sends the line (and drawing) out.
void ProcessFrame(HandTracker& tracker, Frame& f, const DetectArgs& args,
                  LineSink& sink, Totals& totals) {
  const auto start = std::chrono::steady_clock::now();
  f.keypoints.hands = tracker.Process(f.bgr);
  totals.seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto& stats = tracker.last_frame_stats();
  totals.frames++;
  totals.palm_runs += stats.ran_palm_detector;
  totals.landmark_runs += stats.landmark_runs;
  totals.hands += static_cast<long>(f.keypoints.hands.size());
  totals.frames_with_hands += !f.keypoints.hands.empty();
  sink.Add(KeypointFrameToJson(f.keypoints));
  if (!args.draw.empty()) {
    for (const auto& lm : tracker.last_landmarks()) DrawRegion(f.bgr, lm.region);
    DrawHands(f.bgr, f.keypoints.hands);
    const fs::path path = fs::path(args.draw) / f.draw_name;
    fs::create_directories(path.parent_path());
    if (!cv::imwrite(path.string(), f.bgr))
      ThrowIo("cannot write drawing", ErrorLocation(path.string()));
  }
}

// A list of image files, each a new scene (no tracking between them), or a session's
// capture steps per camera (tracking off too: steps are seconds apart).
void RunImages(HandTracker& tracker,
               const std::vector<std::pair<fs::path, Frame>>& items,
               const DetectArgs& args,
               const std::function<LineSink&(const std::string&)>& sink, Totals& totals) {
  Progress progress("hands detect", items.size());
  for (const auto& [path, meta] : items) {
    if (g_stop) break;
    Frame f = meta;
    f.bgr = cv::imread(path.string(), cv::IMREAD_COLOR);
    if (f.bgr.empty()) {
      spdlog::warn("skipping unreadable image {}", path.string());
      totals.unreadable.push_back(path.string());
      progress.Tick();
      continue;
    }
    tracker.Reset();
    ProcessFrame(tracker, f, args, sink(f.keypoints.camera), totals);
    progress.Tick();
  }
}

void RunStream(HandTracker& tracker, cv::VideoCapture& cap, bool live,
               const DetectArgs& args, LineSink& sink, Totals& totals) {
  const double fps = cap.get(cv::CAP_PROP_FPS);
  const long count = live ? 0 : static_cast<long>(cap.get(cv::CAP_PROP_FRAME_COUNT));
  const long total = args.max_frames > 0 && (count <= 0 || args.max_frames < count)
                         ? args.max_frames
                         : count;
  Progress progress("hands detect", total > 0 ? static_cast<std::size_t>(total) : 0);
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; !g_stop && (args.max_frames <= 0 || i < args.max_frames); ++i) {
    Frame f;
    if (!cap.read(f.bgr) || f.bgr.empty()) break;
    f.keypoints.frame = i;
    f.keypoints.camera = args.camera_name;
    f.keypoints.t =
        live ? std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                   .count()
             : (fps > 0 ? i / fps : cap.get(cv::CAP_PROP_POS_MSEC) / 1000.0);
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%06ld.png", i);
    f.draw_name = name;
    ProcessFrame(tracker, f, args, sink, totals);
    progress.Tick();
  }
}

std::vector<std::pair<fs::path, Frame>> ListInputs(const DetectArgs& args) {
  std::vector<std::pair<fs::path, Frame>> items;
  auto add = [&](const fs::path& path, long frame, const std::string& camera,
                 std::string draw) {
    Frame f;
    f.keypoints.frame = frame;
    f.keypoints.camera = camera;
    f.draw_name = std::move(draw);
    items.emplace_back(path, std::move(f));
  };
  if (!args.image.empty()) {
    if (!fs::exists(args.image))
      ThrowBadInput("image not found", ErrorLocation(args.image));
    add(args.image, 0, args.camera_name, fs::path(args.image).stem().string() + ".png");
  } else if (!args.images.empty()) {
    if (!fs::is_directory(args.images))
      ThrowBadInput("not a folder", ErrorLocation(args.images));
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(args.images)) {
      if (e.is_regular_file() && IsImageFile(e.path())) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty())
      ThrowBadInput("no images in the folder", ErrorLocation(args.images));
    for (std::size_t i = 0; i < files.size(); ++i) {
      add(files[i], static_cast<long>(i), args.camera_name,
          files[i].stem().string() + ".png");
    }
  } else if (!args.session.empty()) {
    const SessionLayout layout(args.session);
    const SessionSpec spec = ReadSessionSpec(layout.SessionYaml());
    for (const std::string& camera : spec.cameras) {
      for (int step = 0; step < spec.num_steps; ++step) {
        add(layout.CaptureImage(step, camera), step, camera,
            camera + "/" + StepName(step) + ".png");
      }
    }
  }
  return items;
}

int RunDetect(const DetectArgs& args) {
  const int sources = !args.image.empty() + !args.images.empty() + !args.video.empty() +
                      (args.camera >= 0) + !args.session.empty();
  if (sources != 1) {
    ThrowUsage("give exactly one of SESSION, --image, --images, --video, --camera");
  }
  if (!args.session.empty() && !args.out.empty()) {
    ThrowUsage("--out is not used with SESSION (it writes SESSION/keypoints/<camera>.jsonl)");
  }
  if (NumThreads() > 0) cv::setNumThreads(NumThreads());
  HandTrackerOptions options;
  options.complexity = args.model == "lite" ? ModelComplexity::kLite
                                            : ModelComplexity::kFull;
  options.models_dir = args.models;
  options.max_hands = args.max_hands;
  options.min_detection_score = args.min_detection;
  options.min_presence = args.min_presence;
  options.mirrored = args.mirrored;
  const bool stream = !args.video.empty() || args.camera >= 0;
  options.track = stream && !args.no_track;
  options.Check();

  // A session gets SESSION/keypoints/<camera>.jsonl (what `hands triangulate` reads);
  // anything else one stream.
  LineSink sink(args.out);
  std::map<std::string, LineSink> per_camera;
  auto sink_for = [&](const std::string& camera) -> LineSink& {
    if (args.session.empty()) return sink;
    const fs::path path = fs::path(args.session) / "keypoints" / (camera + ".jsonl");
    return per_camera.try_emplace(camera, path.string()).first->second;
  };
  Totals totals;
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  if (stream) {
    cv::VideoCapture cap;
    if (!args.video.empty()) {
      if (!fs::is_regular_file(args.video) || !cap.open(args.video)) {
        ThrowBadInput(
            "cannot open the video", ErrorLocation(args.video),
            "check the path and that OpenCV's video backends can decode the file");
      }
    } else if (!cap.open(args.camera)) {
      ThrowIo("cannot open camera " + std::to_string(args.camera), {},
              "check that the device exists (/dev/video*) and is not in use");
    }
    HandTracker tracker(options);
    RunStream(tracker, cap, args.camera >= 0, args, sink, totals);
  } else {
    const auto items = ListInputs(args);
    HandTracker tracker(options);
    RunImages(tracker, items, args, sink_for, totals);
  }
  sink.Finish();
  for (const auto& [camera, camera_sink] : per_camera) camera_sink.Finish();
  const bool lines_on_stdout = args.session.empty() && sink.to_stdout();
  const std::string out = !args.session.empty()
                              ? (fs::path(args.session) / "keypoints").string()
                              : (lines_on_stdout ? "-" : args.out);

  const double ms = totals.frames ? 1000.0 * totals.seconds / totals.frames : 0.0;
  nlohmann::ordered_json summary = {{"frames", totals.frames},
                                    {"frames_with_hands", totals.frames_with_hands},
                                    {"hands", totals.hands},
                                    {"unreadable", totals.unreadable},
                                    {"palm_detector_runs", totals.palm_runs},
                                    {"landmark_runs", totals.landmark_runs},
                                    {"model", args.model},
                                    {"tracking", options.track},
                                    {"ms_per_frame", ms},
                                    {"out", out}};
  // With the keypoints on stdout, the summary goes to stderr.
  FILE* where = lines_on_stdout ? stderr : stdout;
  if (args.json) {
    std::fprintf(where, "%s\n", summary.dump().c_str());
  } else if (!IsQuiet() || !lines_on_stdout) {
    std::fprintf(
        where,
        "hands detect: %ld frames, %ld with hands, %ld hands; %ld unreadable; palm "
        "detector on %ld frames; %.1f ms per frame (%s model%s)\n",
        totals.frames, totals.frames_with_hands, totals.hands,
        static_cast<long>(totals.unreadable.size()), totals.palm_runs, ms,
        args.model.c_str(), options.track ? ", tracking" : "");
  }
  return totals.frames == 0 && !totals.unreadable.empty() ? 3 : 0;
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
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--out", a->out,
                  "Keypoint JSON lines (DESIGN.md); '-' or none = stdout");
  sub->add_option("--draw", a->draw, "Folder for drawings of the detections (PNG)");
  sub->add_option("--model", a->model, "full (more accurate) or lite (faster)")
      ->check(CLI::IsMember({"full", "lite"}));
  sub->add_option("--models", a->models,
                  "Folder of the converted models (default: build tree)");
  sub->add_option("--max-hands", a->max_hands, "At most this many hands per frame")
      ->check(CLI::PositiveNumber);
  sub->add_option("--min-detection", a->min_detection, "Palm probability for a new hand")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--min-presence", a->min_presence,
                  "Presence probability to keep a hand")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--camera-name", a->camera_name, "The \"camera\" of the JSON lines");
  sub->add_option("--max-frames", a->max_frames, "Stop a video or camera after N frames")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--mirrored", a->mirrored,
                "Input is a mirrored (selfie) view: sides swap");
  sub->add_flag("--no-track", a->no_track, "Video: detect palms on every frame");
  sub->add_flag("--json", a->json,
                "JSON summary (on stderr when keypoints go to stdout)");
  sub->callback([action, a] { *action = [a] { return RunDetect(*a); }; });
}

}  // namespace hoikit::cli
