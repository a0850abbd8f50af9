// The whole-mesh forward pass with doubles (mesh_skinning.h, PosedHandVerticesOfDoubles
// and PosedHandVerticesBatch) over the blocks of mesh_blocks.h: per block of 16
// vertices, the 48 rest coordinates (template, shape and pose blend shapes) in one
// sweep over the block's arrays, then each vertex skinned from its nonzero weights
// (both in mesh_block_sums.h).
#include <algorithm>
#include <array>
#include <string>

#include "hoikit/core/error.h"
#include "hoikit/hand/mesh_block_sums.h"
#include "hoikit/hand/mesh_skinning.h"

namespace hoikit {
namespace {

constexpr int kBatch = kHandMeshBlockHands;  // hands sharing one sweep

HandMeshSkinningTransforms SkinningTransforms(const PosedHandSkeleton<double>& skeleton) {
  HandMeshSkinningTransforms t{};
  for (int j = 0; j < kMeshJoints; ++j) {
    double* g = t.data() + 16 * j;
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < 3; ++k) g[4 * c + k] = skeleton.rotations[j](k, c);
    }
    for (int k = 0; k < 3; ++k) g[12 + k] = skeleton.offsets[j](k);
  }
  return t;
}

void Skin(const HandMeshModel& model, const HandMeshSkinningTransforms& transforms,
          int block, const double* sums, double* out) {
  const int first = block * kHandMeshBlockVertices;
  const int count = std::min(kHandMeshBlockVertices, model.num_vertices() - first);
  SkinHandMeshVertices(transforms, model.weight_begins().data(),
                       model.weight_joints().data(), model.weight_values().data(), first,
                       count, sums, out);
}

}  // namespace

Eigen::Matrix3Xd PosedHandVerticesOfDoubles(const HandMeshModel& model,
                                            const PosedHandSkeleton<double>& skeleton,
                                            const double* betas) {
  const HandMeshSkinningTransforms transforms = SkinningTransforms(skeleton);
  // The pose features that are not exactly zero (a joint at its rest rotation adds
  // nothing).
  std::array<int, kMeshPoseFeatures> active;
  int num_active = 0;
  for (int p = 0; p < kMeshPoseFeatures; ++p) {
    if (skeleton.pose_feature(p) != 0.0) active[num_active++] = p;
  }
  const HandMeshBlocks& blocks = model.blocks();
  Eigen::Matrix3Xd vertices(3, model.num_vertices());
  for (int b = 0; b < blocks.num_blocks; ++b) {
    alignas(64) double sums[kHandMeshBlockRows];
    SumHandMeshBlock(blocks, b, betas, skeleton.pose_feature.data(), active.data(),
                     num_active, sums);
    Skin(model, transforms, b, sums, vertices.data());
  }
  return vertices;
}

std::vector<Eigen::Matrix3Xd> PosedHandVerticesBatch(
    const HandMeshModel& model, std::span<const PosedHandSkeleton<double>> skeletons,
    const Eigen::MatrixXd& betas) {
  if (betas.rows() != model.num_shape() ||
      betas.cols() != static_cast<Eigen::Index>(skeletons.size())) {
    ThrowUsage("betas are " + std::to_string(betas.rows()) + " x " +
               std::to_string(betas.cols()) + ", expected " +
               std::to_string(model.num_shape()) + " x " +
               std::to_string(skeletons.size()) + " (shape x hands)");
  }
  const int count = static_cast<int>(skeletons.size());
  std::vector<Eigen::Matrix3Xd> vertices(count, Eigen::Matrix3Xd(3, model.num_vertices()));
  const HandMeshBlocks& blocks = model.blocks();
  int h = 0;
  for (; h + kBatch <= count; h += kBatch) {
    std::array<HandMeshSkinningTransforms, kBatch> transforms;
    const double* b[kBatch];
    const double* f[kBatch];
    for (int i = 0; i < kBatch; ++i) {
      transforms[i] = SkinningTransforms(skeletons[h + i]);
      b[i] = betas.col(h + i).data();
      f[i] = skeletons[h + i].pose_feature.data();
    }
    for (int block = 0; block < blocks.num_blocks; ++block) {
      alignas(64) double sums[kBatch][kHandMeshBlockRows];
      double* const sum_of[kBatch] = {sums[0], sums[1], sums[2], sums[3]};
      SumHandMeshBlockFour(blocks, block, b, f, sum_of);
      for (int i = 0; i < kBatch; ++i) {
        Skin(model, transforms[i], block, sums[i], vertices[h + i].data());
      }
    }
  }
  for (; h < count; ++h) {
    vertices[h] = PosedHandVerticesOfDoubles(model, skeletons[h], betas.col(h).data());
  }
  return vertices;
}

}  // namespace hoikit
