// The hand mesh model's forward pass (hand/mesh_skinning.h) on one core, on a random
// model with MANO's array sizes (778 vertices, 10 shape directions, 135 pose blend
// shapes; testing/hand_mesh_models.h), and on the stand-in (413 vertices):
//   BM_Skeleton       full pose from 45 axis-angles, rest joints, rigid transforms
//   BM_Keypoints      the skeleton and the 21 keypoints (5 tip vertices skinned)
//   BM_Mesh           the skeleton and every vertex: what "the forward pass" means
//                     (/0 dense weights, /2 four weights per vertex, /1 the stand-in,
//                     all with half-precision posedirs; /3 as /2 with float32 ones)
//   BM_MeshKernels    BM_Mesh/2 with each kernel variant (AVX-512, AVX2, plain loops)
//   BM_MeshBatch      BM_Mesh's vertices for 4 or 16 hands per call (divide by them)
//   BM_PoseBlendOnly  the pose blend product alone as it was before mesh_blocks.h
//                     (double 3V x 135 row-major times 135), for scale
//   BM_StreamSum      summing 3V x 135 doubles, floats or 16-bit values: the memory-
//                     bandwidth reference
//   BM_KeypointsJet   BM_Keypoints with ceres::Jet<double, 61> (every parameter)
//   BM_KeypointDerivatives  the 21 keypoints with their closed-form derivatives by all
//                     61 parameters (hand/keypoint_jacobian.h): what BM_KeypointsJet
//                     computes, without Jets
// Run: build/bench/hoikit_hand_mesh_bench --benchmark_repetitions=9
//      --benchmark_report_aggregates_only=true  (the medians are what docs cite)
#include <benchmark/benchmark.h>
#include <ceres/jet.h>

#include <array>
#include <cstdint>
#include <fmt/format.h>
#include <vector>

#include "hoikit/hand/keypoint_jacobian.h"
#include "hoikit/hand/mesh_block_sums.h"
#include "hoikit/hand/mesh_skinning.h"
#include "hoikit/hand/standin_hand.h"
#include "hoikit/testing/hand_mesh_models.h"

namespace hoikit {
namespace {

constexpr int kParameters = 3 + 45 + 10 + 3;

// 0: MANO's sizes, dense weights; 1: the stand-in; 2: MANO's sizes, 4 weights per vertex
// (these three with half-precision posedirs, pose_dirs_half.h, the default); 3: as 2
// with float32 posedirs (the float kernels).
HandMeshModel Model(int which) {
  switch (which) {
    case 1:
      return HandMeshModel(StandInHandArrays(HandSide::kRight));
    case 2:
      return HandMeshModel(testing::RandomManoSizedArrays(1, 4));
    case 3:
      return HandMeshModel(testing::RandomManoSizedArrays(1, 4, true));
    default:
      return HandMeshModel(testing::RandomManoSizedArrays(1));
  }
}

Eigen::Matrix<double, kParameters, 1> Parameters() {
  std::srand(3);
  Eigen::Matrix<double, kParameters, 1> x =
      0.4 * Eigen::Matrix<double, kParameters, 1>::Random();
  x.tail<3>() << 0.05, -0.02, 0.4;
  return x;
}

void Label(benchmark::State& state, const HandMeshModel& model) {
  state.SetLabel(std::to_string(model.num_vertices()) + " vertices, " +
                 fmt::format("{:.1f}", model.mean_weights_per_vertex()) +
                 " weights per vertex, " + std::string(HandMeshBlockSumsVariant()) +
                 " kernels");
}

void BM_Skeleton(benchmark::State& state) {
  const HandMeshModel model = Model(static_cast<int>(state.range(0)));
  const auto x = Parameters();
  for (auto _ : state) {
    const auto full = FullHandPose(model, HandPoseSpace{}, x.data(), x.data() + 3);
    const auto skeleton =
        PoseHandSkeleton(model, full.data(), x.data() + 48, x.data() + 58);
    benchmark::DoNotOptimize(skeleton.joints[15].data());
  }
  Label(state, model);
}
BENCHMARK(BM_Skeleton)->Arg(0)->Unit(benchmark::kMicrosecond);

void BM_Keypoints(benchmark::State& state) {
  const HandMeshModel model = Model(static_cast<int>(state.range(0)));
  const auto x = Parameters();
  for (auto _ : state) {
    const auto full = FullHandPose(model, HandPoseSpace{}, x.data(), x.data() + 3);
    const auto skeleton =
        PoseHandSkeleton(model, full.data(), x.data() + 48, x.data() + 58);
    const auto keypoints = PosedHandKeypoints(model, skeleton, x.data() + 48);
    benchmark::DoNotOptimize(keypoints[20].data());
  }
  Label(state, model);
}
BENCHMARK(BM_Keypoints)->Arg(0)->Arg(2)->Unit(benchmark::kMicrosecond);

void MeshLoop(benchmark::State& state, int which) {
  const HandMeshModel model = Model(which);
  const auto x = Parameters();
  for (auto _ : state) {
    const auto full = FullHandPose(model, HandPoseSpace{}, x.data(), x.data() + 3);
    const auto skeleton =
        PoseHandSkeleton(model, full.data(), x.data() + 48, x.data() + 58);
    const Eigen::Matrix3Xd vertices = PosedHandVertices(model, skeleton, x.data() + 48);
    benchmark::DoNotOptimize(vertices.data());
  }
  Label(state, model);
}
void BM_Mesh(benchmark::State& state) { MeshLoop(state, static_cast<int>(state.range(0))); }
BENCHMARK(BM_Mesh)->Arg(0)->Arg(2)->Arg(1)->Arg(3)->Unit(benchmark::kMicrosecond);

// BM_Mesh/2 with each kernel variant the CPU runs (mesh_block_sums.h), 0 = the best.
void BM_MeshKernels(benchmark::State& state) {
  const auto variants = AvailableHandMeshBlockSumsVariants();
  if (state.range(0) >= static_cast<int>(variants.size())) {
    state.SkipWithError("not on this CPU");
    return;
  }
  UseHandMeshBlockSumsVariant(variants[state.range(0)]);
  MeshLoop(state, static_cast<int>(state.range(1)));
  UseHandMeshBlockSumsVariant(variants.front());
}
BENCHMARK(BM_MeshKernels)->Args({0, 2})->Args({1, 2})->Args({2, 2})
    ->Args({0, 3})->Args({1, 3})->Args({2, 3})->Unit(benchmark::kMicrosecond);

// Several hands per call (PosedHandVerticesBatch): the time per hand is the CPU time
// divided by the first argument; the second chooses the model as BM_Mesh's.
void BM_MeshBatch(benchmark::State& state) {
  const HandMeshModel model = Model(static_cast<int>(state.range(1)));
  const int hands = static_cast<int>(state.range(0));
  std::vector<PosedHandSkeleton<double>> skeletons;
  Eigen::MatrixXd betas(model.num_shape(), hands);
  for (int h = 0; h < hands; ++h) {
    auto x = Parameters();
    x.head<48>() *= 1.0 + 0.1 * h;  // different poses
    betas.col(h) = x.segment(48, model.num_shape());
    const auto full = FullHandPose(model, HandPoseSpace{}, x.data(), x.data() + 3);
    skeletons.push_back(
        PoseHandSkeleton(model, full.data(), betas.col(h).data(), x.data() + 58));
  }
  for (auto _ : state) {
    const auto vertices = PosedHandVerticesBatch(model, skeletons, betas);
    benchmark::DoNotOptimize(vertices.back().data());
  }
  state.counters["hands"] = hands;
  Label(state, model);
}
BENCHMARK(BM_MeshBatch)->Args({4, 0})->Args({4, 2})->Args({16, 2})
    ->Unit(benchmark::kMicrosecond);

// The pose blend product as it was before the blocks (mesh_blocks.h): MANO's
// row-major 3V x 135 layout in double precision, by Eigen's matrix-vector product.
void BM_PoseBlendOnly(benchmark::State& state) {
  const HandMeshModel model = Model(0);
  const RowMatrixXd pose_dirs = model.arrays().pose_dirs.cast<double>();
  const Eigen::Matrix<double, kMeshPoseFeatures, 1> feature =
      Eigen::Matrix<double, kMeshPoseFeatures, 1>::Random();
  Eigen::VectorXd offsets(3 * model.num_vertices());
  for (auto _ : state) {
    offsets.noalias() = pose_dirs * feature;
    benchmark::DoNotOptimize(offsets.data());
  }
  Label(state, model);
}
BENCHMARK(BM_PoseBlendOnly)->Unit(benchmark::kMicrosecond);

// The memory-bandwidth reference: summing an array of 3V x 135 values (MANO's
// posedirs' size) as doubles (/64, 2.5 MB), floats (/32, 1.26 MB) or 16-bit values
// (/16, 0.63 MB: the halves' size), nothing else.
// On a loaded machine the ratio BM_Mesh / BM_StreamSum is what carries over.
template <typename Scalar>
void StreamSum(benchmark::State& state) {
  const Eigen::Matrix<Scalar, Eigen::Dynamic, 1> values =
      Eigen::Matrix<Scalar, Eigen::Dynamic, 1>::Random(3 * 778 * kMeshPoseFeatures);
  for (auto _ : state) {
    Scalar sum = values.sum();
    benchmark::DoNotOptimize(sum);
  }
  state.SetBytesProcessed(state.iterations() * values.size() * sizeof(Scalar));
}
void BM_StreamSum(benchmark::State& state) {
  if (state.range(0) == 64) {
    StreamSum<double>(state);
  } else if (state.range(0) == 32) {
    StreamSum<float>(state);
  } else {
    StreamSum<std::uint16_t>(state);  // unsigned: the sum wraps, defined
  }
}
BENCHMARK(BM_StreamSum)->Arg(64)->Arg(32)->Arg(16)->Unit(benchmark::kMicrosecond);

void BM_KeypointsJet(benchmark::State& state) {
  using Jet = ceres::Jet<double, kParameters>;
  const HandMeshModel model = Model(0);
  const auto x = Parameters();
  std::array<Jet, kParameters> jets;
  for (int i = 0; i < kParameters; ++i) jets[i] = Jet(x(i), i);
  for (auto _ : state) {
    const auto full = FullHandPose(model, HandPoseSpace{}, jets.data(), jets.data() + 3);
    const auto skeleton =
        PoseHandSkeleton(model, full.data(), jets.data() + 48, jets.data() + 58);
    const auto keypoints = PosedHandKeypoints(model, skeleton, jets.data() + 48);
    benchmark::DoNotOptimize(keypoints[20].data());
  }
  Label(state, model);
}
BENCHMARK(BM_KeypointsJet)->Unit(benchmark::kMicrosecond);

void BM_KeypointDerivatives(benchmark::State& state) {
  const HandMeshModel model = Model(static_cast<int>(state.range(0)));
  const auto x = Parameters();
  for (auto _ : state) {
    const auto full = FullHandPose(model, HandPoseSpace{}, x.data(), x.data() + 3);
    const HandKeypointDerivatives d =
        PosedHandKeypointDerivatives(model, full.data(), x.data() + 48, x.data() + 58);
    benchmark::DoNotOptimize(d.d_full_pose.data());
  }
  Label(state, model);
}
BENCHMARK(BM_KeypointDerivatives)->Arg(0)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hoikit

BENCHMARK_MAIN();
