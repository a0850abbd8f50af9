// The multi-view hand fit (handfit/hand_fit.h) on one core: the stand-in model seen by a
// ring of 12 cameras (testing/hand_fit_scene.h: 1.5 px noise, 3 mm triangulation
// noise), 30 frames, items = hand-frames:
//   BM_FitSequential  steps 1-2 only: each frame warm-started from the previous one,
//                     shape fixed (the "warm-started fit", >= 30 frames/s)
//   BM_FitJoint       steps 1-3: the joint pass over the sequence with the shape free
// Run: build/bench/hoikit_hand_fit_bench --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "hoikit/handfit/hand_fit.h"
#include "hoikit/testing/hand_fit_scene.h"

namespace hoikit {
namespace {

const testing::HandFitScene& Scene() {
  static const testing::HandFitScene scene = [] {
    testing::HandFitSceneOptions o;
    o.num_cameras = 12;
    o.num_frames = 30;
    return testing::MakeHandFitScene(o);
  }();
  return scene;
}

void Run(benchmark::State& state, const HandFitOptions& options) {
  const testing::HandFitScene& scene = Scene();
  for (auto _ : state) {
    const HandFit fit = FitHandSequence(scene.model, scene.cameras, scene.frames, options);
    benchmark::DoNotOptimize(fit.shape.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(scene.frames.size()));
}

void BM_FitSequential(benchmark::State& state) {
  HandFitOptions options;
  options.estimate_shape = false;
  options.joint = false;
  options.fixed_shape = Scene().shape;
  Run(state, options);
}
BENCHMARK(BM_FitSequential)->Unit(benchmark::kMillisecond);

void BM_FitJoint(benchmark::State& state) {
  Run(state, HandFitOptions{});
}
BENCHMARK(BM_FitJoint)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hoikit

BENCHMARK_MAIN();
