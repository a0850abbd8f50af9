// The multi-view hand fit (handfit/hand_fit.h) on one core: the stand-in model seen by a
// ring of 12 cameras (testing/hand_fit_scene.h: 1.5 px noise, 3 mm triangulation
// noise), 30 frames, items = hand-frames:
//   BM_FitSequential  steps 1-2 only: each frame warm-started from the previous one,
//                     shape fixed (the "warm-started fit", >= 30 frames/s)
//   BM_FitJoint       steps 1-3: the joint pass over the sequence with the shape free
//   BM_KeypointCost   one frame's keypoint terms (12 views) with Jacobians
//                     (handfit/keypoint_cost.h), items = evaluations; /1: values only
// Run: build/bench/hoikit_hand_fit_bench --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "hoikit/handfit/hand_fit.h"
#include "hoikit/handfit/keypoint_cost.h"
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

void BM_KeypointCost(benchmark::State& state) {
  const testing::HandFitScene& scene = Scene();
  const HandFitFrame& frame = scene.frames[0];
  const std::vector<char> use_2d(frame.observations.size(), 1);
  std::array<char, kNumHandKeypoints> use_3d;
  use_3d.fill(1);
  HandKeypointTerms terms;
  terms.model = &scene.model;
  terms.cameras = &scene.cameras;
  terms.frame = &frame;
  terms.use_2d = &use_2d;
  terms.use_3d = &use_3d;
  const HandKeypointCost cost(terms);
  const HandMeshParameters& truth = scene.truth[0];
  const double* blocks[] = {truth.global_rotation.data(), truth.hand_pose.data(),
                            scene.shape.data(), truth.translation.data()};
  const int n = cost.num_residuals();
  std::vector<double> residuals(n), j0(n * 3), j1(n * 45), j2(n * 10), j3(n * 3);
  double* jacobians[] = {j0.data(), j1.data(), j2.data(), j3.data()};
  const bool values_only = state.range(0) == 1;
  for (auto _ : state) {
    cost.Evaluate(blocks, residuals.data(), values_only ? nullptr : jacobians);
    benchmark::DoNotOptimize(residuals.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::to_string(frame.observations.size()) + " observations, " +
                 std::to_string(n) + " compressed residuals");
}
BENCHMARK(BM_KeypointCost)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hoikit

BENCHMARK_MAIN();
