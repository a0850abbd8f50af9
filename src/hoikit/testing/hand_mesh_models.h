// A random hand mesh model with MANO's array sizes (778 vertices, 1538 faces, 10 shape
// directions, 135 pose blend shapes, 45 x 45 PCA basis), for the forward pass's
// benchmark and the comparison with numpy: every array random and (by default) dense,
// so nothing is cheaper than in MANO.
// Header-only: the test or benchmark that includes it links hoikit_hand.
#pragma once

#include <random>

#include "hoikit/hand/mesh_model.h"
#include "hoikit/hand/pose_dirs_half.h"

namespace hoikit::testing {

// `weights_per_vertex` nonzero skinning weights per vertex (16: dense; a skinned hand
// mesh has a few per vertex).
// posedirs rounded to half precision (pose_dirs_half.h, the default of imported MANO
// models) unless float32_pose_dirs.
inline HandMeshArrays RandomManoSizedArrays(unsigned seed, int weights_per_vertex = 16,
                                            bool float32_pose_dirs = false) {
  constexpr int kVertices = 778, kFaces = 1538, kShape = 10;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto random = [&](Eigen::Index rows, Eigen::Index cols, double scale) {
    RowMatrixXd m(rows, cols);
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = scale * normal(rng);
    return m;
  };
  HandMeshArrays a;
  a.description = "random model with MANO's array sizes (tests and benchmarks)";
  a.template_vertices = 0.05 * random(3, kVertices, 1.0);  // a hand-sized cloud
  a.faces.resize(3, kFaces);
  std::uniform_int_distribution<int> vertex(0, kVertices - 1);
  for (int i = 0; i < a.faces.size(); ++i) a.faces.data()[i] = vertex(rng);
  a.joint_regressor = random(kMeshJoints, kVertices, 0.0);
  for (int i = 0; i < a.joint_regressor.size(); ++i)
    a.joint_regressor.data()[i] = unit(rng);
  for (int j = 0; j < kMeshJoints; ++j) {
    a.joint_regressor.row(j) /= a.joint_regressor.row(j).sum();
  }
  a.skinning_weights.resize(kMeshJoints, kVertices);
  for (int i = 0; i < a.skinning_weights.size(); ++i) {
    a.skinning_weights.data()[i] = unit(rng);
  }
  for (int v = 0; v < kVertices; ++v) {
    for (int zeroed = 0; zeroed < kMeshJoints - weights_per_vertex;) {
      double& w = a.skinning_weights(vertex(rng) % kMeshJoints, v);
      if (w != 0.0) {
        w = 0.0;
        ++zeroed;
      }
    }
    a.skinning_weights.col(v) /= a.skinning_weights.col(v).sum();
  }
  a.shape_dirs = random(3 * kVertices, kShape, 0.003);
  const RowMatrixXd pose_dirs = random(3 * kVertices, kMeshPoseFeatures, 0.002);
  a.pose_dirs = float32_pose_dirs ? RowMatrixXf(pose_dirs.cast<float>())
                                  : RoundPoseDirsToHalf(pose_dirs);
  a.pca_components = random(kMeshHandPoseDims, kMeshHandPoseDims, 0.3);
  a.pca_mean = random(kMeshHandPoseDims, 1, 0.2);
  a.tip_vertices = {744, 320, 443, 554, 671};
  return a;
}

}  // namespace hoikit::testing
