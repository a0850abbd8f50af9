// Reading keypoint JSON lines (io/hands/keypoints_jsonl.h): a file of 20,000 lines,
// one camera frame each with two hands of 21 pixel keypoints and 21 world points
// (~3.7 kB a line, 74 MB), read whole; and one line parsed. Run:
// build/bench/hoikit_keypoints_jsonl_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/io/hands/keypoints_jsonl.h"

namespace hoikit {
namespace {

constexpr int kFrames = 20000;

KeypointFrame MakeFrame(int f) {
  KeypointFrame frame;
  frame.frame = f;
  frame.camera = "cam0";
  frame.t = f / 30.0;
  for (int h = 0; h < 2; ++h) {
    HandDetection d;
    d.side = h == 0 ? HandSide::kLeft : HandSide::kRight;
    d.score = 0.9 + 0.001 * (f % 50);
    std::array<Eigen::Vector3d, kNumHandKeypoints> world;
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      const double a = 0.37 * f + 1.3 * k + h;
      d.keypoints[k].pixel = {640 + 300 * std::sin(a), 360 + 200 * std::cos(a)};
      d.keypoints[k].score = 0.5 + 0.4 * std::sin(a * 1.7) * std::sin(a * 1.7);
      world[k] = {0.05 * std::sin(a), 0.05 * std::cos(a), 0.02 * std::sin(2 * a)};
    }
    d.world = world;
    frame.hands.push_back(d);
  }
  return frame;
}

const std::filesystem::path& TestFile() {
  static const std::filesystem::path path = [] {
    const std::filesystem::path p =
        std::filesystem::temp_directory_path() / "hoikit_keypoints_jsonl_bench.jsonl";
    std::vector<KeypointFrame> frames;
    for (int f = 0; f < kFrames; ++f) frames.push_back(MakeFrame(f));
    WriteKeypointsJsonl(p, frames);
    return p;
  }();
  return path;
}

void BM_ReadKeypointsJsonl(benchmark::State& state) {
  const std::filesystem::path& path = TestFile();
  for (auto _ : state) {
    const KeypointFile file = ReadKeypointsJsonl(path);
    benchmark::DoNotOptimize(file.frames.data());
  }
  state.SetItemsProcessed(state.iterations() * kFrames);
  state.SetBytesProcessed(state.iterations() *
                          static_cast<std::int64_t>(std::filesystem::file_size(path)));
  state.SetLabel("lines/s");
}
BENCHMARK(BM_ReadKeypointsJsonl)->Unit(benchmark::kMillisecond);

void BM_ParseKeypointLine(benchmark::State& state) {
  const std::string line = KeypointFrameToJson(MakeFrame(7));
  for (auto _ : state) {
    const KeypointFrame frame = ParseKeypointLine(line, "bench", 1);
    benchmark::DoNotOptimize(frame.hands.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(line.size()));
}
BENCHMARK(BM_ParseKeypointLine);

}  // namespace
}  // namespace hoikit

BENCHMARK_MAIN();
