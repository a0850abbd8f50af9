// The whole-mesh pass (mesh_vertices.cc over mesh_blocks.h and mesh_block_sums.h)
// against the per-vertex one (PosedHandVertex: MANO's formulas vertex by vertex from
// the arrays in their file order), and the batched pass against the single one.
#include <gtest/gtest.h>

#include <cstdio>
#include <string_view>
#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/hand/mesh_block_sums.h"
#include "hoikit/hand/mesh_skinning.h"
#include "hoikit/hand/pose_dirs_half.h"
#include "hoikit/hand/standin_hand.h"
#include "hoikit/testing/hand_mesh_models.h"

namespace hoikit {
namespace {

// Random parameters (61: global rotation, 45 axis-angles, 10 betas, translation).
Eigen::VectorXd Parameters(int seed, int num_shape) {
  std::srand(static_cast<unsigned>(seed));
  Eigen::VectorXd x = 0.5 * Eigen::VectorXd::Random(48 + num_shape + 3);
  x.tail<3>() << 0.1, -0.05, 0.5;
  return x;
}

PosedHandSkeleton<double> Skeleton(const HandMeshModel& model, const Eigen::VectorXd& x) {
  const auto full = FullHandPose(model, HandPoseSpace{}, x.data(), x.data() + 3);
  return PoseHandSkeleton(model, full.data(), x.data() + 48,
                          x.data() + 48 + model.num_shape());
}

double MaxDifferenceToPerVertex(const HandMeshModel& model,
                                const PosedHandSkeleton<double>& skeleton,
                                const double* betas, const Eigen::Matrix3Xd& vertices) {
  double worst = 0.0;
  for (int v = 0; v < model.num_vertices(); ++v) {
    const Eigen::Vector3d one = PosedHandVertex(model, skeleton, betas, v);
    worst = std::max(worst, (vertices.col(v) - one).cwiseAbs().maxCoeff());
  }
  return worst;
}

// How far a kernel may be from the per-vertex formulas: ~1e-16 m of fused multiply-add
// rounding, and for AVX-512 on halves (mesh_block_sums.cc SumAvx512Half) the float32
// sums per joint, at most 11 2^-24 sum_p |f_p posedirs_vp| per coordinate.
double KernelTolerance(const HandMeshModel& model, const PosedHandSkeleton<double>& skeleton,
                       std::string_view variant) {
  if (variant != "avx512" || !model.blocks().has_half()) return 1e-15;
  const Eigen::VectorXd per_coordinate =
      0x1p-24 * 11.0 *
      (model.arrays().pose_dirs.cast<double>().cwiseAbs() * skeleton.pose_feature.cwiseAbs());
  return per_coordinate.maxCoeff() + 1e-15;
}

class MeshVerticesTest : public ::testing::TestWithParam<int> {
 protected:
  // 0: MANO's sizes, dense weights; 1: MANO's sizes, 4 weights; 2: the stand-in (all
  // three with half-precision posedirs: the half kernels); 3: MANO's sizes, 4 weights,
  // float32 posedirs (the float kernels).
  HandMeshModel Model() const {
    switch (GetParam()) {
      case 0:
        return HandMeshModel(testing::RandomManoSizedArrays(2));
      case 1:
        return HandMeshModel(testing::RandomManoSizedArrays(2, 4));
      case 3:
        return HandMeshModel(testing::RandomManoSizedArrays(2, 4, true));
      default:
        return HandMeshModel(StandInHandArrays(HandSide::kRight));
    }
  }
};

// Every instruction-set variant this CPU runs (the plain loops always).
TEST_P(MeshVerticesTest, WholeMeshEqualsVertexByVertex) {
  const HandMeshModel model = Model();
  const std::string_view best = HandMeshBlockSumsVariant();
  const std::vector<std::string_view> variants = AvailableHandMeshBlockSumsVariants();
  EXPECT_EQ(variants.front(), best);
  EXPECT_EQ(variants.back(), "generic");
  for (const std::string_view variant : variants) {
    UseHandMeshBlockSumsVariant(variant);
    for (int seed = 0; seed < 3; ++seed) {
      const Eigen::VectorXd x = Parameters(seed, model.num_shape());
      const auto skeleton = Skeleton(model, x);
      const Eigen::Matrix3Xd vertices =
          PosedHandVertices(model, skeleton, x.data() + 48);
      const double difference =
          MaxDifferenceToPerVertex(model, skeleton, x.data() + 48, vertices);
      EXPECT_LE(difference, KernelTolerance(model, skeleton, variant)) << variant;
      if (seed == 0) std::printf("%s: %.3g m from the formulas\n", variant.data(), difference);
    }
    const std::vector<PosedHandSkeleton<double>> four(
        4, Skeleton(model, Parameters(9, model.num_shape())));
    const Eigen::MatrixXd betas =
        Parameters(9, model.num_shape()).segment(48, model.num_shape()).replicate(1, 4);
    const auto batch = PosedHandVerticesBatch(model, four, betas);
    EXPECT_LT(MaxDifferenceToPerVertex(model, four[3], betas.col(3).data(), batch[3]),
              1e-15)
        << variant;
  }
  UseHandMeshBlockSumsVariant(best);
  EXPECT_THROW(UseHandMeshBlockSumsVariant("sse9"), Error);
}

// Joints at their rest rotation give pose features that are exactly zero, which the
// pass skips.
TEST_P(MeshVerticesTest, SkippedZeroFeaturesChangeNothing) {
  const HandMeshModel model = Model();
  Eigen::VectorXd x = Parameters(7, model.num_shape());
  x.segment(3, 45) = -model.arrays().pca_mean;  // hand pose + mean = 0
  x.segment(3 + 3 * 4, 3) << 0.3, -0.2, 0.1;    // but joint 5
  const auto skeleton = Skeleton(model, x);
  EXPECT_EQ((skeleton.pose_feature.array() != 0.0).count(), 9);
  const Eigen::Matrix3Xd vertices = PosedHandVertices(model, skeleton, x.data() + 48);
  EXPECT_LE(MaxDifferenceToPerVertex(model, skeleton, x.data() + 48, vertices),
            KernelTolerance(model, skeleton, HandMeshBlockSumsVariant()));
}

TEST_P(MeshVerticesTest, BatchEqualsOneHandAtATime) {
  const HandMeshModel model = Model();
  const int hands = 6;  // a group of four and two left over
  std::vector<PosedHandSkeleton<double>> skeletons;
  Eigen::MatrixXd betas(model.num_shape(), hands);
  for (int h = 0; h < hands; ++h) {
    const Eigen::VectorXd x = Parameters(20 + h, model.num_shape());
    skeletons.push_back(Skeleton(model, x));
    betas.col(h) = x.segment(48, model.num_shape());
  }
  const std::vector<Eigen::Matrix3Xd> batch =
      PosedHandVerticesBatch(model, skeletons, betas);
  ASSERT_EQ(batch.size(), static_cast<std::size_t>(hands));
  for (int h = 0; h < hands; ++h) {
    const Eigen::Matrix3Xd one =
        PosedHandVertices(model, skeletons[h], betas.col(h).data());
    // The batch always sums in double (SumHandMeshBlockFour).
    EXPECT_LE((batch[h] - one).cwiseAbs().maxCoeff(),
              KernelTolerance(model, skeletons[h], HandMeshBlockSumsVariant()))
        << "hand " << h;
  }
  EXPECT_THROW(PosedHandVerticesBatch(model, skeletons, betas.leftCols(5)), Error);
}

// The blocks' halves times their scales are the model's floats, exactly.
TEST_P(MeshVerticesTest, HalvesHoldTheModelsFloats) {
  const HandMeshModel model = Model();
  const HandMeshBlocks& blocks = model.blocks();
  ASSERT_EQ(blocks.has_half(), GetParam() != 3);
  if (!blocks.has_half()) return;
  for (std::size_t g = 0; g < blocks.pose_scale.size(); ++g) {
    for (int r = 0; r < kHandMeshBlockRows; ++r) {
      const std::size_t i = g * kHandMeshBlockRows + r;
      std::uint16_t bits = 0;
      ASSERT_TRUE(EncodeHalf(blocks.pose_dirs[i] / blocks.pose_scale[g], &bits));
      ASSERT_EQ(bits, blocks.pose_half[i]) << "group " << g << " row " << r;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, MeshVerticesTest, ::testing::Values(0, 1, 2, 3));

}  // namespace
}  // namespace hoikit
