// Acquisition overhead per step against the motion time (seed 004 §5.1: 20 steps of
// 18 degrees). One step of `hoikit acquire auto` costs its motion (160 motor steps at
// 300 steps/s and 1500 steps/s^2: 0.733 s planned) plus what this benchmark times:
//   Trigger         one TRIG round trip over a pseudo-terminal to the fake box
//   Forces/5        five FSR readings (--fsr-samples 5)
//   Capture/W       trigger + grab four cameras that hold a frame ready (what a
//                   hardware-triggered camera costs the host, without its exposure)
//   Commit/W        the step's four PNG images (zlib level 1), folder rename, manifest
//                   and force files, over a 20-step session (fsync'd writes)
//   StepOverhead/W  STATUS + Capture + Forces + Commit: a step without its motion
//   Motion          a real-time ROT of 160 steps and the wait for its end
// W is the image width (16:9). Images are sensor-noise-like (PNG size as the
// simulator's). The virtual cameras' rendering is timed in render_bench.cc.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <opencv2/core.hpp>

#include "hoikit/acquire/camera_capture.h"
#include "hoikit/acquire/serial_transport.h"
#include "hoikit/acquire/testing/fake_box_device.h"
#include "hoikit/pipeline/acquire_motion.h"
#include "hoikit/pipeline/acquire_session.h"

namespace {

namespace fs = std::filesystem;
using namespace hoikit;

testing::FakeBoxDevice& Box() {
  static testing::FakeBoxDevice box([] {
    testing::FakeBoxOptions options;
    options.time_scale = 1.0;
    return options;
  }());
  return box;
}

DeviceClient& Client() {
  static DeviceClient client = [] {
    const std::string port = Box().port();
    DeviceClient c([port] { return OpenSerialPort(port); }, {});
    c.Connect();
    MotionStats stats;
    HomeGripper(c, {}, &stats);
    return c;
  }();
  return client;
}

cv::Mat NoiseImage(int width) {
  cv::Mat image(width * 9 / 16, width, CV_8UC1);
  cv::randn(image, 128, 20);
  return image;
}

class ReadyCamera final : public CameraSource {
 public:
  ReadyCamera(std::string name, cv::Mat frame) : name_(std::move(name)), frame_(frame) {}
  const std::string& Name() const override { return name_; }
  std::string Describe() const override { return "ready"; }
  cv::Mat Grab(const FrameRequest&) override { return frame_.clone(); }

 private:
  std::string name_;
  cv::Mat frame_;
};

CameraSources ReadyCameras(int width) {
  CameraSources cameras;
  for (const char* name : {"left", "right", "top", "front"}) {
    cameras.push_back(std::make_unique<ReadyCamera>(name, NoiseImage(width)));
  }
  return cameras;
}

struct StepSession {
  explicit StepSession(int steps) {
    root = fs::temp_directory_path() / ("hoikit_acquire_bench_" + std::to_string(getpid()));
    fs::remove_all(root);
    header = {steps, 3200, {"left", "right", "top", "front"},
              {"thumb", "index", "middle", "pinky"}, "FAKE", "0", 300, 1500, 5};
    session = std::make_unique<CaptureSession>(SessionLayout(root), header, false);
  }
  ~StepSession() { fs::remove_all(root); }
  CaptureStepRecord Record(int k) const {
    return {k, 160 * k, 0.1 * k, 1, 0, UtcTimestamp(), 0, {1, 2, 3, 4}, {1, 2, 3, 4}};
  }
  fs::path root;
  CaptureManifestHeader header;
  std::unique_ptr<CaptureSession> session;
};

void BM_Trigger(benchmark::State& state) {
  DeviceClient& client = Client();
  for (auto _ : state) benchmark::DoNotOptimize(client.Trigger());
}
BENCHMARK(BM_Trigger)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_Forces(benchmark::State& state) {
  DeviceClient& client = Client();
  for (auto _ : state) {
    for (int i = 0; i < state.range(0); ++i) benchmark::DoNotOptimize(client.ReadFsr());
  }
}
BENCHMARK(BM_Forces)->Arg(5)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Capture(benchmark::State& state) {
  DeviceClient& client = Client();
  CameraSources cameras = ReadyCameras(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(CaptureAll(cameras, {FrameKind::kCapture, 0, 0, 3200},
                                        [&] { return client.Trigger(); }, {}));
  }
}
BENCHMARK(BM_Capture)->Arg(640)->Arg(1920)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Commit(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  std::vector<cv::Mat> images(4, NoiseImage(width));
  StepSession s(20);
  int k = 0;
  for (auto _ : state) s.session->CommitStep(s.Record(k++), images, 1);
}
BENCHMARK(BM_Commit)->Arg(640)->Arg(1920)->Iterations(20)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_StepOverhead(benchmark::State& state) {
  DeviceClient& client = Client();
  const int width = static_cast<int>(state.range(0));
  CameraSources cameras = ReadyCameras(width);
  StepSession s(20);
  int k = 0;
  double seconds = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const DeviceStatus at = client.Status();
    const CapturedFrames frames = CaptureAll(cameras, {FrameKind::kCapture, k, at.position, 3200},
                                             [&] { return client.Trigger(); }, {});
    for (int i = 0; i < 5; ++i) benchmark::DoNotOptimize(client.ReadFsr());
    s.session->CommitStep(s.Record(k++), frames.images, 1);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  const double planned_motion_s = 160.0 / 300 + 300.0 / 1500;  // trapezoid, 0.733 s
  state.counters["motion_s"] = planned_motion_s;
  state.counters["overhead_of_motion"] = seconds / k / planned_motion_s;
}
BENCHMARK(BM_StepOverhead)->Arg(640)->Arg(1920)->Iterations(20)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Motion(benchmark::State& state) {
  DeviceClient& client = Client();
  MotionStats stats;
  for (auto _ : state) RotateGripper(client, 160, {}, &stats);
}
BENCHMARK(BM_Motion)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
