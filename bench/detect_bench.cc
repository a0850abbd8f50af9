// The hand detector benchmark: per-frame time of MediaPipe's palm detector
// and landmark model on OpenCV DNN, full and lite, with and without tracking, on 2
// threads. The "video" is a real photograph of one hand (tests/data/hands) moving 2 px
// per frame, so the tracker follows it as it would a slow hand in a webcam stream.
// "CPU" is the main thread's time; with HOIKIT_BENCH_THREADS=1 it is the whole cost of
// a frame, which does not depend on what else the machine runs.
//
//   build/bench/hoikit_detect_bench [--benchmark_filter=Frame]
//
// Needs the converted models (make models); reports an error per benchmark otherwise.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "hoikit/detect/hand_tracker.h"

namespace hoikit {
namespace {

// OpenCV DNN threads: 2 (the machine), or $HOIKIT_BENCH_THREADS.
int Threads() {
  const char* env = std::getenv("HOIKIT_BENCH_THREADS");
  return env ? std::atoi(env) : 2;
}
constexpr int kVideoFrames = 60;

cv::Mat Photo() {
  const char* root = std::getenv("HOIKIT_SOURCE_DIR");
  const std::filesystem::path path =
      std::filesystem::path(root ? root : HOIKIT_SOURCE_DIR) /
      "tests/data/hands/left_palm_a.jpg";
  return cv::imread(path.string());
}

// The photograph shifted along a slow back-and-forth path.
std::vector<cv::Mat> Video() {
  const cv::Mat photo = Photo();
  std::vector<cv::Mat> frames;
  if (photo.empty()) return frames;
  for (int i = 0; i < kVideoFrames; ++i) {
    const double t = i < kVideoFrames / 2 ? i : kVideoFrames - i;
    const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, -2.0 * t, 0, 1, 1.0 * t);
    cv::Mat f;
    cv::warpAffine(photo, f, m, photo.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    frames.push_back(f);
  }
  return frames;
}

ModelComplexity Complexity(const benchmark::State& state) {
  return state.range(0) ? ModelComplexity::kFull : ModelComplexity::kLite;
}

bool HaveModels(benchmark::State& state, ModelComplexity complexity) {
  try {
    FindHandModels({}, complexity);
    return true;
  } catch (const std::exception& e) {
    state.SkipWithError("hand models missing: run `make models`");
    return false;
  }
}

void BM_PalmDetector(benchmark::State& state) {
  cv::setNumThreads(Threads());
  if (!HaveModels(state, Complexity(state))) return;
  PalmDetector detector(FindHandModels({}, Complexity(state)).palm_detector, {});
  cv::Mat rgb;
  cv::cvtColor(Photo(), rgb, cv::COLOR_BGR2RGB);
  for (auto _ : state) benchmark::DoNotOptimize(detector.Detect(rgb));
  state.SetLabel(std::string(ModelComplexityName(Complexity(state))));
}

void BM_LandmarkModel(benchmark::State& state) {
  cv::setNumThreads(Threads());
  if (!HaveModels(state, Complexity(state))) return;
  HandTrackerOptions options;
  options.complexity = Complexity(state);
  options.track = false;
  HandTracker tracker(options);
  const cv::Mat bgr = Photo();
  tracker.Process(bgr);
  if (tracker.last_landmarks().empty()) {
    state.SkipWithError("no hand found in the photograph");
    return;
  }
  const CropRegion region = tracker.last_landmarks()[0].region;
  LandmarkModel model(FindHandModels({}, Complexity(state)).landmarks);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  for (auto _ : state) benchmark::DoNotOptimize(model.Run(rgb, region));
  state.SetLabel(std::string(ModelComplexityName(Complexity(state))));
}

// Whole frames: range(0) full/lite, range(1) tracking, range(2) max hands.
void BM_Frame(benchmark::State& state) {
  cv::setNumThreads(Threads());
  if (!HaveModels(state, Complexity(state))) return;
  HandTrackerOptions options;
  options.complexity = Complexity(state);
  options.track = state.range(1) != 0;
  options.max_hands = static_cast<int>(state.range(2));
  HandTracker tracker(options);
  const std::vector<cv::Mat> video = Video();
  if (video.empty()) {
    state.SkipWithError("test photograph not found (set HOIKIT_SOURCE_DIR)");
    return;
  }
  // One frame before timing: the tracker's first frame always runs the palm detector.
  tracker.Process(video[0]);
  std::size_t i = 1;
  long palm_runs = 0, hands = 0;
  for (auto _ : state) {
    hands += static_cast<long>(tracker.Process(video[i++ % video.size()]).size());
    palm_runs += tracker.last_frame_stats().ran_palm_detector;
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
  state.counters["palm_runs_per_frame"] =
      static_cast<double>(palm_runs) / static_cast<double>(state.iterations());
  state.counters["hands_per_frame"] =
      static_cast<double>(hands) / static_cast<double>(state.iterations());
  state.SetLabel(std::string(ModelComplexityName(Complexity(state))) +
                 (options.track ? " tracking" : " no tracking") + ", max " +
                 std::to_string(options.max_hands) + " hands");
}

BENCHMARK(BM_PalmDetector)
    ->ArgName("full")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LandmarkModel)
    ->ArgName("full")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Frame)
    ->ArgNames({"full", "track", "max_hands"})
    ->Args({1, 0, 1})
    ->Args({1, 1, 1})
    ->Args({1, 1, 2})
    ->Args({0, 0, 1})
    ->Args({0, 1, 1})
    ->Args({0, 1, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace hoikit

BENCHMARK_MAIN();
