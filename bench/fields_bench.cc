// Interaction fields (seed 003 §A): one frame's pair of fields F^{a->b} and F^{b->a}
// between a 778-vertex hand (MANO's count) and a 2,000-vertex object, by the KD-trees
// of metrics/interaction_fields.h (trees built inside the timing, as per frame) and by
// brute force. Points on ellipsoid surfaces of hand and object size, the hand 1 cm off
// the object; items/s are query vertices per second (778 + 2,000 per frame).
//
//   hoikit_fields_bench [--benchmark_filter=KdTree]
#include <benchmark/benchmark.h>

#include <random>

#include "hoikit/metrics/interaction_fields.h"
#include "hoikit/metrics/nearest_neighbor.h"

namespace {

Eigen::Matrix3Xd Surface(std::mt19937& rng, int n, const Eigen::Vector3d& axes,
                         const Eigen::Vector3d& centre) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Matrix3Xd p(3, n);
  for (int i = 0; i < n; ++i) {
    p.col(i) = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized().cwiseProduct(axes) +
               centre;
  }
  return p;
}

struct Frame {
  Eigen::Matrix3Xd hand, object;
  Frame() {
    std::mt19937 rng(7);
    hand = Surface(rng, 778, {0.09, 0.04, 0.025}, {0.0, 0.0, 0.085});
    object = Surface(rng, 2000, {0.05, 0.05, 0.05}, {0.0, 0.0, 0.0});
  }
};

void BM_FieldsKdTree(benchmark::State& state) {
  const Frame frame;
  for (auto _ : state) {
    auto fields = hoikit::ComputeInteractionFields({{'r', frame.hand}, {'t', frame.object}});
    benchmark::DoNotOptimize(fields);
  }
  state.SetItemsProcessed(state.iterations() * (778 + 2000));
}
BENCHMARK(BM_FieldsKdTree)->Unit(benchmark::kMicrosecond);

void BM_FieldsBruteForce(benchmark::State& state) {
  const Frame frame;
  for (auto _ : state) {
    Eigen::VectorXd rt = hoikit::BruteForceNearestDistances(frame.hand, frame.object);
    Eigen::VectorXd tr = hoikit::BruteForceNearestDistances(frame.object, frame.hand);
    benchmark::DoNotOptimize(rt);
    benchmark::DoNotOptimize(tr);
  }
  state.SetItemsProcessed(state.iterations() * (778 + 2000));
}
BENCHMARK(BM_FieldsBruteForce)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
