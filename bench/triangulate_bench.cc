// Keypoints triangulated per second on one core with 12 views:
// RANSAC over view pairs, refinement and the noise-adaptive pass included, 2 px
// noise and 20 % gross errors. Run: build/bench/hoikit_triangulate_bench
#include <benchmark/benchmark.h>

#include "hoikit/core/parallel.h"
#include "hoikit/multiview/batch_triangulation.h"
#include "hoikit/testing/point_batch.h"
#include "hoikit/testing/ring_rig.h"

namespace hoikit {
namespace {

void BM_TriangulateBatch(benchmark::State& state) {
  SetNumThreads(1);
  const ViewSet views =
      ViewSet::FromRig(testing::RingRig(static_cast<int>(state.range(0))));
  const testing::SyntheticBatch data = testing::MakeBatch(views, 4096, 2.0, 0.2, 1);
  BatchTriangulationOptions options;
  options.point.method =
      state.range(1) == 0 ? RobustMethod::kRansac : RobustMethod::kBestSubset;
  for (auto _ : state) {
    const BatchTriangulation result = TriangulateBatch(views, data.batch, options);
    benchmark::DoNotOptimize(result.points.data());
  }
  state.SetItemsProcessed(state.iterations() * data.batch.num_points());
  state.SetLabel(state.range(1) == 0 ? "ransac, keypoints/s/core"
                                     : "subset, keypoints/s/core");
}
BENCHMARK(BM_TriangulateBatch)
    ->Args({12, 0})
    ->Args({4, 0})
    ->Args({12, 1})
    ->Unit(benchmark::kMillisecond);

void BM_SingleRansacPoint(benchmark::State& state) {
  const ViewSet views = ViewSet::FromRig(testing::RingRig(12));
  const testing::SyntheticBatch data = testing::MakeBatch(views, 256, 2.0, 0.2, 2);
  const RobustTriangulationOptions options;
  std::size_t p = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(TriangulateRobust(views, data.batch.Point(p), options, p));
    p = (p + 1) % data.batch.num_points();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SingleRansacPoint);

}  // namespace
}  // namespace hoikit

BENCHMARK_MAIN();
