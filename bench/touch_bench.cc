// The live touch benchmark (`hoikit touch`, seed 000 end to end) on a 640x480 MJPG
// video made from a real photograph of a hand (tests/data/hands) moving 2 px per frame.
// Each iteration times, on the same frames,
//   bare_ms: the landmark model's bare OpenCV DNN inference (net.forward on the blob of
//     each frame's hand crop, prepared before timing), per frame;
//   touch_ms: the whole loop of `hoikit touch --video` (decode on the prefetch thread,
//     tracker with the palm detector when the hand is lost, ranging, touch events, one
//     JSON line per frame formatted), per frame;
// and reports their medians over the iterations, `ratio` = touch / bare (the target:
// <= 1.1), the latency's median and 95th percentile (grab to events), the palm
// detector's runs per frame. For the full and the lite model. OpenCV DNN on 2 threads, or
// $HOIKIT_BENCH_THREADS.
//
//   build/bench/hoikit_touch_bench [--benchmark_filter=lite]
//
// Needs the converted models (make models); reports an error per benchmark otherwise.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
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

// The landmark model alone, as the touch loop runs it: net.forward on the blob of each
// frame's hand crop (the crops the tracker chose on the decoded frames).
class BareLandmarks {
 public:
  explicit BareLandmarks(ModelComplexity complexity) {
    HandTrackerOptions options;
    options.complexity = complexity;
    options.max_hands = 1;
    HandTracker tracker(options);
    cv::VideoCapture capture(Video().video.string());
    cv::Mat bgr, rgb;
    while (capture.read(bgr)) {
      tracker.Process(bgr);
      if (tracker.last_landmarks().empty()) continue;
      cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
      blobs_.push_back(CropToBlob(rgb, tracker.last_landmarks()[0].region, 224,
                                  cv::BORDER_REPLICATE));
    }
    net_ = cv::dnn::readNet(FindHandModels({}, complexity).landmarks.string());
    names_ = net_.getUnconnectedOutLayersNames();
    if (!blobs_.empty()) {  // OpenCV DNN sets its layers up on the first forward
      net_.setInput(blobs_.front());
      net_.forward(outs_, names_);
    }
  }
  bool empty() const { return blobs_.empty(); }
  // One pass over every frame's crop; seconds per frame.
  double Pass() {
    const auto start = std::chrono::steady_clock::now();
    for (const cv::Mat& blob : blobs_) {
      net_.setInput(blob);
      net_.forward(outs_, names_);
      benchmark::DoNotOptimize(outs_.data());
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
           static_cast<double>(blobs_.size());
  }

 private:
  std::vector<cv::Mat> blobs_;
  cv::dnn::Net net_;
  std::vector<cv::String> names_;
  std::vector<cv::Mat> outs_;
};

// One iteration: a bare landmark pass over the frames, then the touch loop over the
// same video; alternating them keeps the load of a shared machine the same for both.
// The ratio is the median of the iterations' ratios.
void BM_Touch(benchmark::State& state) {
  if (!Ready(state)) return;
  BareLandmarks bare(Complexity(state));
  if (bare.empty()) {
    state.SkipWithError("no hand found in the video");
    return;
  }
  TouchStageOptions options;
  options.tracker.complexity = Complexity(state);
  double frames = 0, palm_runs = 0, ranged = 0;
  std::vector<double> bare_ms, touch_ms, ratios, medians, p95s;
  for (auto _ : state) {
    const double bare_s = bare.Pass();
    TouchStageCallbacks callbacks;
    std::size_t bytes = 0;
    callbacks.on_frame = [&](const TouchFrame& f) {
      bytes += TouchFrameJson(f, "hoikit").dump().size();
    };
    const TouchStageSummary s = RunTouch({FrameStreamInput::Kind::kVideo, Video().video},
                                         Video().camera, {}, options, callbacks);
    benchmark::DoNotOptimize(bytes);
    // The stage's own wall time of its frame loop (opening the video and loading the
    // models are not counted).
    const double frame_s = s.seconds / static_cast<double>(s.frames);
    bare_ms.push_back(1e3 * bare_s);
    touch_ms.push_back(1e3 * frame_s);
    ratios.push_back(frame_s / bare_s);
    frames += static_cast<double>(s.frames);
    palm_runs += static_cast<double>(s.palm_detector_runs);
    ranged += static_cast<double>(s.ranged);
    medians.push_back(s.latency_median_ms);
    p95s.push_back(s.latency_p95_ms);
  }
  state.counters["bare_ms"] = Median(bare_ms);
  state.counters["touch_ms"] = Median(touch_ms);
  state.counters["ratio"] = Median(ratios);
  state.counters["latency_median_ms"] = Median(medians);
  state.counters["latency_p95_ms"] = Median(p95s);
  state.counters["palm_runs_per_frame"] = palm_runs / frames;
  state.counters["ranged_share"] = ranged / frames;
  state.SetLabel(std::string(ModelComplexityName(Complexity(state))));
}

BENCHMARK(BM_Touch)->ArgName("full")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)
    ->Iterations(3)->UseRealTime();

}  // namespace
}  // namespace hoikit

BENCHMARK_MAIN();
