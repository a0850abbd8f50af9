// The hand mesh model's forward pass (hand/mesh_skinning.h) on one core, on a random
// model with MANO's array sizes (778 vertices, 10 shape directions, 135 pose blend
// shapes; testing/hand_mesh_models.h), and on the stand-in (413 vertices):
//   BM_Skeleton       full pose from 45 axis-angles, rest joints, rigid transforms
//   BM_Keypoints      the skeleton and the 21 keypoints (5 tip vertices skinned)
//   BM_Mesh           the skeleton and every vertex: what "the forward pass" means
//                     (/0 dense weights, /2 four weights per vertex, /1 the stand-in)
//   BM_PoseBlendOnly  the pose blend product alone (3V x 135 times 135), for scale
//   BM_KeypointsJet   BM_Keypoints with ceres::Jet<double, 61> (every parameter)
//   BM_KeypointDerivatives  the 21 keypoints with their closed-form derivatives by all
//                     61 parameters (hand/keypoint_jacobian.h): what BM_KeypointsJet
//                     computes, without Jets
// Run: build/bench/hoikit_hand_mesh_bench --benchmark_repetitions=9
//      --benchmark_report_aggregates_only=true  (the medians are what docs cite)
#include <benchmark/benchmark.h>
#include <ceres/jet.h>

#include <array>
#include <fmt/format.h>

#include "hoikit/hand/keypoint_jacobian.h"
#include "hoikit/hand/mesh_skinning.h"
#include "hoikit/hand/standin_hand.h"
#include "hoikit/testing/hand_mesh_models.h"

namespace hoikit {
namespace {

constexpr int kParameters = 3 + 45 + 10 + 3;

// 0: MANO's sizes, dense weights; 1: the stand-in; 2: MANO's sizes, 4 weights per vertex.
HandMeshModel Model(int which) {
  switch (which) {
    case 1:
      return HandMeshModel(StandInHandArrays(HandSide::kRight));
    case 2:
      return HandMeshModel(testing::RandomManoSizedArrays(1, 4));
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
                 " weights per vertex");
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

void BM_Mesh(benchmark::State& state) {
  const HandMeshModel model = Model(static_cast<int>(state.range(0)));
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
BENCHMARK(BM_Mesh)->Arg(0)->Arg(2)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_PoseBlendOnly(benchmark::State& state) {
  const HandMeshModel model = Model(0);
  const Eigen::Matrix<double, kMeshPoseFeatures, 1> feature =
      Eigen::Matrix<double, kMeshPoseFeatures, 1>::Random();
  Eigen::VectorXd offsets(3 * model.num_vertices());
  for (auto _ : state) {
    offsets.noalias() = model.arrays().pose_dirs * feature;
    benchmark::DoNotOptimize(offsets.data());
  }
  Label(state, model);
}
BENCHMARK(BM_PoseBlendOnly)->Unit(benchmark::kMicrosecond);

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
