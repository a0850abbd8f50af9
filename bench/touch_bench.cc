// The live touch benchmark (`hoikit touch`, seed 000 end to end): on a 640x480 MJPG
// video made from a real photograph of a hand (tests/data/hands) moving 2 px per frame,
//   BM_Landmark: the landmark model's bare OpenCV DNN inference (net.forward on the
//     blob of each frame's hand crop, prepared before timing), per frame;
//   BM_Touch: the whole touch loop of `hoikit touch --video` (decode on the prefetch
//     thread, tracker with the palm detector when the hand is lost, ranging, touch
//     events, one JSON line per frame formatted), per frame, with the latency's median
//     and 95th percentile, the palm detector's runs and `ratio` = its per-frame time
//     over BM_Landmark's of the same model in the same run (the target: <= 1.1).
// Both for the full and the lite model. OpenCV DNN on 2 threads, or
// $HOIKIT_BENCH_THREADS.
//
//   build/bench/hoikit_touch_bench [--benchmark_filter=lite]
//
// Needs the converted models (make models); reports an error per benchmark otherwise.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <opencv2/core/utility.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <unistd.h>
#include <vector>

#include "hoikit/acquire/testing/test_video.h"
#include "hoikit/core/median.h"
#include "hoikit/detect/crop_region.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/pipeline/touch_stage.h"
#include "hoikit/report/touch_report.h"

namespace hoikit {
namespace {

constexpr int kFrames = 90;

int Threads() {
  const char* env = std::getenv("HOIKIT_BENCH_THREADS");
  return env ? std::atoi(env) : 2;
}

ModelComplexity Complexity(const benchmark::State& state) {
  return state.range(0) ? ModelComplexity::kFull : ModelComplexity::kLite;
}

// The video and its camera model, written once to a temporary folder.
struct TouchVideo {
  std::filesystem::path dir, video, camera;
  std::vector<cv::Mat> frames;
  bool ok = false;

  TouchVideo() {
    const char* root = std::getenv("HOIKIT_SOURCE_DIR");
    const cv::Mat photo = cv::imread((std::filesystem::path(root ? root : HOIKIT_SOURCE_DIR) /
                                      "tests/data/hands/left_palm_a.jpg")
                                         .string());
    if (photo.empty()) return;
    dir = std::filesystem::temp_directory_path() /
          ("hoikit_touch_bench_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    video = dir / "hand.avi";
    camera = dir / "camera.yaml";
    frames = testing::MovingPhotoFrames(photo, kFrames, {640, 480});
    testing::WriteMjpgVideo(video, frames);
    WriteIntrinsicsYaml(camera, Camera::Pinhole(CameraModel::kOpenCV, 640, 480, 600, 600,
                                                319.5, 239.5));
    ok = true;
  }
  ~TouchVideo() {
    std::error_code ec;
    if (!dir.empty()) std::filesystem::remove_all(dir, ec);
  }
};

const TouchVideo& Video() {
  static const TouchVideo video;
  return video;
}

bool Ready(benchmark::State& state) {
  cv::setNumThreads(Threads());
  try {
    FindHandModels({}, Complexity(state));
  } catch (const std::exception&) {
    state.SkipWithError("hand models missing: run `make models`");
    return false;
  }
  if (!Video().ok) {
    state.SkipWithError("test photograph not found (set HOIKIT_SOURCE_DIR)");
    return false;
  }
  return true;
}

// BM_Landmark's per-frame seconds by model, for BM_Touch's ratio.
std::map<ModelComplexity, double>& BareSeconds() {
  static std::map<ModelComplexity, double> seconds;
  return seconds;
}

void BM_Landmark(benchmark::State& state) {
  if (!Ready(state)) return;
  // The crops the tracker uses on the decoded frames (what BM_Touch's model sees).
  HandTrackerOptions options;
  options.complexity = Complexity(state);
  options.max_hands = 1;
  HandTracker tracker(options);
  cv::VideoCapture capture(Video().video.string());
  std::vector<cv::Mat> blobs;
  cv::Mat bgr, rgb;
  while (capture.read(bgr)) {
    tracker.Process(bgr);
    if (tracker.last_landmarks().empty()) continue;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    blobs.push_back(CropToBlob(rgb, tracker.last_landmarks()[0].region, 224,
                               cv::BORDER_REPLICATE));
  }
  if (blobs.empty()) {
    state.SkipWithError("no hand found in the video");
    return;
  }
  cv::dnn::Net net = cv::dnn::readNet(FindHandModels({}, Complexity(state)).landmarks.string());
  const std::vector<cv::String> names = net.getUnconnectedOutLayersNames();
  std::vector<cv::Mat> outs;
  std::size_t i = 0;
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    net.setInput(blobs[i++ % blobs.size()]);
    net.forward(outs, names);
    benchmark::DoNotOptimize(outs.data());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  BareSeconds()[Complexity(state)] = seconds / static_cast<double>(state.iterations());
  state.counters["frame_ms"] = 1e3 * seconds / static_cast<double>(state.iterations());
  state.SetLabel(std::string(ModelComplexityName(Complexity(state))));
}

void BM_Touch(benchmark::State& state) {
  if (!Ready(state)) return;
  TouchStageOptions options;
  options.tracker.complexity = Complexity(state);
  double frames = 0, palm_runs = 0, ranged = 0, seconds = 0;
  std::vector<double> medians, p95s;
  for (auto _ : state) {
    TouchStageCallbacks callbacks;
    std::size_t bytes = 0;
    callbacks.on_frame = [&](const TouchFrame& f) {
      bytes += TouchFrameJson(f, "hoikit").dump().size();
    };
    const TouchStageSummary s = RunTouch({FrameStreamInput::Kind::kVideo, Video().video},
                                         Video().camera, {}, options, callbacks);
    benchmark::DoNotOptimize(bytes);
    frames += static_cast<double>(s.frames);
    seconds += s.seconds;
    palm_runs += static_cast<double>(s.palm_detector_runs);
    ranged += static_cast<double>(s.ranged);
    medians.push_back(s.latency_median_ms);
    p95s.push_back(s.latency_p95_ms);
  }
  // The stage's own wall time of its frame loop (from the first frame to the end of
  // the stream; opening the video and loading the models are not counted).
  const double frame_s = seconds / frames;
  state.counters["frame_ms"] = 1e3 * frame_s;
  const auto bare = BareSeconds().find(Complexity(state));
  if (bare != BareSeconds().end()) state.counters["ratio"] = frame_s / bare->second;
  state.counters["latency_median_ms"] = Median(medians);
  state.counters["latency_p95_ms"] = Median(p95s);
  state.counters["palm_runs_per_frame"] = palm_runs / frames;
  state.counters["ranged_share"] = ranged / frames;
  state.SetLabel(std::string(ModelComplexityName(Complexity(state))));
}

BENCHMARK(BM_Landmark)->ArgName("full")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_Touch)->ArgName("full")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)
    ->Iterations(3)->UseRealTime();

}  // namespace
}  // namespace hoikit

BENCHMARK_MAIN();
