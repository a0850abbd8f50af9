#include "hoikit/pipeline/hands_detect_stage.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <utility>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"
#include "hoikit/core/progress.h"
#include "hoikit/detect/draw_hands.h"
#include "hoikit/io/base/image_file.h"
#include "hoikit/io/hands/detection_drawing.h"
#include "hoikit/io/hands/keypoints_jsonl.h"
#include "hoikit/io/session/session.h"
#include "hoikit/pipeline/drawing_names.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;
using Kind = HandsDetectInput::Kind;

// One input frame of any source.
struct Frame {
  cv::Mat bgr;
  KeypointFrame keypoints;  // frame, camera, t filled by the source
  std::string draw_name;    // file name of its drawing
};

// Where the frames go: the callback, or collected for a file written at the end.
class FrameSink {
 public:
  // `timed`: the frames have capture times (not so for still images).
  FrameSink(fs::path path, const HandsDetectCallbacks::FrameCallback* callback, bool timed)
      : path_(std::move(path)), callback_(callback), timed_(timed) {}
  void Add(const KeypointFrame& frame) {
    if (callback_ != nullptr) {
      if (*callback_) (*callback_)(frame, timed_);
    } else {
      frames_.push_back(frame);
    }
  }
  void Finish() const {
    if (callback_ == nullptr) WriteKeypointsJsonl(path_, frames_, timed_);
  }

 private:
  fs::path path_;
  const HandsDetectCallbacks::FrameCallback* callback_;
  bool timed_;
  std::vector<KeypointFrame> frames_;
};

bool Stopped(const HandsDetectCallbacks& callbacks) {
  return callbacks.stop != nullptr && callbacks.stop->load();
}

bool IsImageFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" ||
         ext == ".tif" || ext == ".tiff" || ext == ".ppm" || ext == ".pgm" ||
         ext == ".webp";
}

// Runs the tracker on one frame and sends the frame (and drawing) out.
void ProcessFrame(HandTracker& tracker, Frame& f, const HandsDetectOptions& options,
                  FrameSink& sink, HandsDetectSummary& totals) {
  const auto start = std::chrono::steady_clock::now();
  f.keypoints.hands = tracker.Process(f.bgr);
  totals.seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto& stats = tracker.last_frame_stats();
  totals.frames++;
  totals.palm_detector_runs += stats.ran_palm_detector;
  totals.landmark_runs += stats.landmark_runs;
  totals.hands += static_cast<long>(f.keypoints.hands.size());
  totals.frames_with_hands += !f.keypoints.hands.empty();
  sink.Add(f.keypoints);
  if (!options.draw.empty()) {
    for (const auto& lm : tracker.last_landmarks()) DrawRegion(f.bgr, lm.region);
    DrawHands(f.bgr, f.keypoints.hands);
    WriteDetectionDrawing(options.draw / f.draw_name, f.bgr);
  }
}

// A list of image files, each a new scene (no tracking between them), or a session's
// capture steps per camera (tracking off too: steps are seconds apart).
void RunImages(HandTracker& tracker, const std::vector<std::pair<fs::path, Frame>>& items,
               const HandsDetectOptions& options, const HandsDetectCallbacks& callbacks,
               const std::function<FrameSink&(const std::string&)>& sink,
               HandsDetectSummary& totals) {
  Progress progress("hands detect", items.size());
  for (const auto& [path, meta] : items) {
    if (Stopped(callbacks)) break;
    Frame f = meta;
    f.bgr = ReadImage(path, ImageColour::kBgr);
    if (f.bgr.empty()) {
      totals.unreadable.push_back(path.string());
      if (callbacks.on_unreadable) callbacks.on_unreadable(path.string());
      progress.Tick();
      continue;
    }
    tracker.Reset();
    ProcessFrame(tracker, f, options, sink(f.keypoints.camera), totals);
    progress.Tick();
  }
}

void RunStream(HandTracker& tracker, cv::VideoCapture& cap, bool live,
               const HandsDetectOptions& options, const HandsDetectCallbacks& callbacks,
               FrameSink& sink, HandsDetectSummary& totals) {
  const double fps = cap.get(cv::CAP_PROP_FPS);
  const long count = live ? 0 : static_cast<long>(cap.get(cv::CAP_PROP_FRAME_COUNT));
  const long max_frames = options.max_frames;
  const long total =
      max_frames > 0 && (count <= 0 || max_frames < count) ? max_frames : count;
  Progress progress("hands detect", total > 0 ? static_cast<std::size_t>(total) : 0);
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; !Stopped(callbacks) && (max_frames <= 0 || i < max_frames); ++i) {
    Frame f;
    if (!cap.read(f.bgr) || f.bgr.empty()) break;
    f.keypoints.frame = i;
    f.keypoints.camera = options.camera_name;
    f.keypoints.t =
        live ? std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                   .count()
             : (fps > 0 ? i / fps : cap.get(cv::CAP_PROP_POS_MSEC) / 1000.0);
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%06ld.png", i);
    f.draw_name = name;
    ProcessFrame(tracker, f, options, sink, totals);
    progress.Tick();
  }
}

std::vector<std::pair<fs::path, Frame>> ListInputs(const HandsDetectInput& input,
                                                   const HandsDetectOptions& options) {
  std::vector<std::pair<fs::path, Frame>> items;
  auto add = [&](const fs::path& path, long frame, const std::string& camera,
                 std::string draw) {
    Frame f;
    f.keypoints.frame = frame;
    f.keypoints.camera = camera;
    f.keypoints.image = path.string();
    f.draw_name = std::move(draw);
    items.emplace_back(path, std::move(f));
  };
  const std::string path = input.path.string();
  if (input.kind == Kind::kImage) {
    if (!fs::exists(input.path)) ThrowBadInput("image not found", ErrorLocation(path));
    add(input.path, 0, options.camera_name, input.path.stem().string() + ".png");
  } else if (input.kind == Kind::kImages) {
    if (!fs::is_directory(input.path)) ThrowBadInput("not a folder", ErrorLocation(path));
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(input.path)) {
      if (e.is_regular_file() && IsImageFile(e.path())) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) ThrowBadInput("no images in the folder", ErrorLocation(path));
    const std::vector<std::string> drawings = StillImageDrawingNames(files);
    for (std::size_t i = 0; i < files.size(); ++i) {
      add(files[i], static_cast<long>(i), options.camera_name, drawings[i]);
    }
  } else if (input.kind == Kind::kSession) {
    const SessionLayout layout(input.path);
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

}  // namespace

void HandsDetectOptions::Check() const {
  tracker.Check();
  HOIKIT_CHECK_OPTION(HandsDetectOptions, max_frames, max_frames >= 0);
}

double HandsDetectSummary::MsPerFrame() const {
  return frames ? 1000.0 * seconds / frames : 0.0;
}

std::string HandsDetectSummary::BriefReport() const {
  return fmt::format(
      "Hands detect ({} model{}): {} frames, {} with hands, {} hands; {} unreadable; "
      "palm detector on {} frames, {} landmark runs; {:.1f} ms per frame -> {}.",
      ModelComplexityName(model), tracking ? ", tracking" : "", frames, frames_with_hands,
      hands, unreadable.size(), palm_detector_runs, landmark_runs, MsPerFrame(), out);
}

HandsDetectSummary DetectHands(const HandsDetectInput& input,
                               const HandsDetectOptions& options,
                               const HandsDetectCallbacks& callbacks) {
  const bool stream = input.kind == Kind::kVideo || input.kind == Kind::kCamera;
  const bool session = input.kind == Kind::kSession;
  HandTrackerOptions tracker_options = options.tracker;
  tracker_options.track = stream && options.track_streams;
  if (NumThreads() > 0) cv::setNumThreads(NumThreads());
  options.Check();
  tracker_options.Check();
  // The drawings' folder before any work: one that cannot be created fails at once.
  if (!options.draw.empty()) CreateOutputFolder(options.draw);

  // A session gets SESSION/keypoints/<camera>.jsonl; anything else one stream.
  const bool to_callback = !session && (options.out.empty() || options.out == "-");
  const bool still = input.kind == Kind::kImage || input.kind == Kind::kImages;
  FrameSink sink(options.out, to_callback ? &callbacks.on_frame : nullptr, !still);
  std::map<std::string, FrameSink> per_camera;
  auto sink_for = [&](const std::string& camera) -> FrameSink& {
    if (!session) return sink;
    const fs::path path = input.path / "keypoints" / (camera + ".jsonl");
    return per_camera.try_emplace(camera, path, nullptr, true).first->second;
  };
  HandsDetectSummary summary;
  if (stream) {
    cv::VideoCapture cap;
    if (input.kind == Kind::kVideo) {
      if (!fs::is_regular_file(input.path) || !cap.open(input.path.string())) {
        ThrowBadInput(
            "cannot open the video", ErrorLocation(input.path.string()),
            "check the path and that OpenCV's video backends can decode the file");
      }
    } else if (!cap.open(input.camera_index)) {
      ThrowIo("cannot open camera " + std::to_string(input.camera_index), {},
              "check that the device exists (/dev/video*) and is not in use");
    }
    HandTracker tracker(tracker_options);
    RunStream(tracker, cap, input.kind == Kind::kCamera, options, callbacks, sink,
              summary);
  } else {
    const auto items = ListInputs(input, options);
    HandTracker tracker(tracker_options);
    RunImages(tracker, items, options, callbacks, sink_for, summary);
  }
  if (!session) sink.Finish();
  for (const auto& [camera, camera_sink] : per_camera) camera_sink.Finish();
  summary.model = tracker_options.complexity;
  summary.tracking = tracker_options.track;
  summary.lines_to_callback = to_callback;
  summary.out = session ? (input.path / "keypoints").string()
                        : (to_callback ? "-" : options.out.string());
  return summary;
}

}  // namespace hoikit
