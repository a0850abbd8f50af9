// Per-frame cost of every monocular ranging model (hoikit's full per-frame
// ranging, without detection, must cost at most 10 µs). Each iteration ranges one frame
// of a simulated hands-mono session, cycling through 2000 frames of all conditions, and
// includes the undistortion of the keypoints (ObservePalm). "hoikit_stream" adds the
// One-Euro filter and the touch tracker, i.e. everything `hoikit range` does per frame
// except JSON parsing and printing. hoikit's subjects carry the detector bias learned on
// the fit frames, so its cost includes removing it.
//
//   build-range/bench/hoikit_ranging_bench --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true   (one command line)
#include <benchmark/benchmark.h>

#include "hoikit/ranging/detector_bias.h"
#include "hoikit/ranging/palm_pnp_ranging.h"
#include "hoikit/ranging/one_euro.h"
#include "hoikit/ranging/touch.h"
#include "hoikit/sim/hands_mono.h"

namespace hoikit {
namespace {

struct Fixture {
  Camera camera;
  std::vector<HandDetection> hands;
  std::vector<int> subject;
  std::vector<PalmCalibration> subjects;
  PaperRangingParams paper;

  Fixture() {
    HandsMonoOptions options;
    options.frames_per_sequence = 14;
    const HandsMonoSession session = SimulateHandsMono(options);
    const RangingDataset data = ToRangingDataset(session);
    camera = data.camera;
    std::vector<PalmObservation> fit;
    std::vector<double> d;
    std::vector<int> hand;
    for (const LabelledFrame& f : data.fit) {
      fit.push_back(ObservePalm(f.detection, camera));
      d.push_back(f.distance);
      hand.push_back(f.subject);
    }
    paper = FitPaperRanging(fit, d, CameraAnglesFromDevice(data.device),
                            AveragePalmTriangle());
    const DetectorBias bias = EstimateDetectorBias(fit, d, hand);
    for (const auto& seq : data.calibration) {
      subjects.push_back(
          CalibratePalm(seq, camera, data.calibration_distance, {}, bias.contraction_px));
    }
    for (std::size_t i = 0; i < data.test.size() && hands.size() < 2000; i += 1) {
      hands.push_back(data.test[i].detection);
      subject.push_back(data.test[i].subject);
    }
  }
};

// Only what the models use: the palm keypoints (and the index tip, for the cursor).
ObservationOptions PalmOnly() {
  ObservationOptions o;
  o.fingers = false;
  return o;
}

const Fixture& GetFixture() {
  static const Fixture fixture;
  return fixture;
}

void BM_ObservePalm(benchmark::State& state) {
  const Fixture& fx = GetFixture();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ObservePalm(fx.hands[i], fx.camera, PalmOnly()));
    i = (i + 1) % fx.hands.size();
  }
}
BENCHMARK(BM_ObservePalm);

void BM_PaperModel(benchmark::State& state) {
  const Fixture& fx = GetFixture();
  const auto model = static_cast<PaperModel>(state.range(0));
  std::size_t i = 0;
  PaperRangingParams params = fx.paper;
  for (auto _ : state) {
    params.subject = fx.subjects[fx.subject[i]];
    const PalmObservation obs = ObservePalm(fx.hands[i], fx.camera, PalmOnly());
    benchmark::DoNotOptimize(RangePaperModel(model, obs, params));
    i = (i + 1) % fx.hands.size();
  }
  state.SetLabel("model" + std::to_string(state.range(0)));
}
BENCHMARK(BM_PaperModel)->DenseRange(1, 4);

void BM_Hoikit(benchmark::State& state) {
  const Fixture& fx = GetFixture();
  std::size_t i = 0;
  for (auto _ : state) {
    const PalmObservation obs = ObservePalm(fx.hands[i], fx.camera, PalmOnly());
    benchmark::DoNotOptimize(RangeHoikit(obs, &fx.subjects[fx.subject[i]]));
    i = (i + 1) % fx.hands.size();
  }
}
BENCHMARK(BM_Hoikit);

void BM_HoikitStream(benchmark::State& state) {
  const Fixture& fx = GetFixture();
  std::size_t i = 0;
  OneEuroFilter filter;
  TouchTracker touch;
  double t = 0.0;
  for (auto _ : state) {
    const PalmObservation obs = ObservePalm(fx.hands[i], fx.camera, PalmOnly());
    const HoikitRange r = RangeHoikit(obs, &fx.subjects[fx.subject[i]]);
    t += 1.0 / 30.0;
    const double d = filter.Filter(r.distance, t);
    benchmark::DoNotOptimize(touch.Update(d));
    i = (i + 1) % fx.hands.size();
  }
}
BENCHMARK(BM_HoikitStream);

}  // namespace
}  // namespace hoikit

BENCHMARK_MAIN();
