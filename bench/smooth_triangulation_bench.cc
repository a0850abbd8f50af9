// The smooth triangulation (multiview/smooth_triangulation.h): hand frames per second on
// one core, with 12 views, 2 px noise and 20 % gross errors, for sequences of 100 to
// 3000 frames (the time per frame stays flat: the cost is linear in frames), with the
// conjugate-gradient steps (the default) and with sparse Cholesky. The per-frame RANSAC
// triangulation that it starts from is made once, outside the timing.
// Run: build/bench/hoikit_smooth_triangulation_bench
#include <benchmark/benchmark.h>

#include "hoikit/core/parallel.h"
#include "hoikit/multiview/smooth_triangulation.h"
#include "hoikit/testing/hand_sequence.h"

namespace hoikit {
namespace {

void BM_SmoothTriangulate(benchmark::State& state) {
  SetNumThreads(1);
  testing::HandSequenceOptions sequence;
  sequence.num_frames = static_cast<int>(state.range(0));
  sequence.num_views = 12;
  const testing::HandSequence data = testing::MakeHandSequence(sequence);
  const BatchTriangulation per_frame = TriangulateBatch(data.views, data.hands.batch, {});
  SmoothTriangulationOptions options;
  options.linear_solver = state.range(1) == 0 ? SmoothLinearSolver::kConjugateGradients
                                              : SmoothLinearSolver::kSparseCholesky;
  int iterations = 0;
  for (auto _ : state) {
    const SmoothTriangulation smooth =
        SmoothTriangulate(data.views, data.hands, data.row_time, per_frame, options);
    iterations = smooth.summary.iterations;
    benchmark::DoNotOptimize(smooth.result.points.data());
  }
  state.SetItemsProcessed(state.iterations() * sequence.num_frames);
  state.counters["lm_iterations"] = iterations;
  state.SetLabel(state.range(1) == 0 ? "cgnr, hand frames/s/core"
                                     : "sparse cholesky, hand frames/s/core");
}
BENCHMARK(BM_SmoothTriangulate)
    ->Args({100, 0})
    ->Args({300, 0})
    ->Args({1000, 0})
    ->Args({3000, 0})
    ->Args({100, 1})
    ->Args({300, 1})
    ->Args({1000, 1})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hoikit

BENCHMARK_MAIN();
