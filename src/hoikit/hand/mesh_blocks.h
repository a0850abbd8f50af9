// A hand mesh model's blend shapes regrouped for the whole-mesh forward pass
// (PosedHandVertices, mesh_skinning.h): blocks of kHandMeshBlockVertices vertices, each
// holding, for its 3 x 16 = 48 coordinate rows, the template, the shape directions and
// the pose blend shapes one after the other, so one pass streams the model's arrays
// once, in address order, and the 48 running sums of a block stay in registers.
//
//   rest[b]       (1 + S) x 48 doubles: row 0 the template coordinates, row 1 + s shape
//                 direction s (metres, per unit beta)
//   pose_dirs[b]  135 x 48 floats: row p the 48 coordinates' blend shape for pose
//                 feature p (mesh_model.h: float32, metres per unit feature)
//   pose_half[b]  the same as 135 x 48 IEEE halves, and pose_scale[b] one power of two
//                 per feature, when the model's posedirs are rounded to half precision
//                 (pose_dirs_half.h: the default for imported MANO and the stand-in);
//                 0.63 MB for MANO's vertices, which fits this machine's L2 cache
//
// Row r of block b is coordinate r % 3 of vertex 16 b + r / 3; the last block is padded
// with zero vertices. The same numbers as HandMeshArrays, only reordered (1.26 MB of
// pose blend shapes and 0.2 MB of the rest for MANO's 778 vertices).
//
// Why: posedirs (778 x 3 x 135) do not fit this machine's 1 MB L2 cache, so the pass is
// bound by how fast they stream from L3; the row-major product with MANO's layout
// (row 3 v + k, 135 values) runs 135-long dot products with a horizontal sum each.
// Measured in bench/hand_mesh_bench.cc (docs/hand_model.md "Accuracy and speed").
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "hoikit/hand/mano_layout.h"

namespace hoikit {

struct HandMeshArrays;

inline constexpr int kHandMeshBlockVertices = 16;
inline constexpr int kHandMeshBlockRows = 3 * kHandMeshBlockVertices;

struct HandMeshBlocks {
  int num_blocks = 0;
  int num_shape = 0;
  std::vector<double> rest;      // num_blocks x (1 + S) x 48
  std::vector<float> pose_dirs;  // num_blocks x 135 x 48
  // The same pose blend shapes as IEEE halves times pose_scale (one power of two per
  // block and feature: pose_dirs_half.h), when every float is exactly one; else empty.
  std::vector<std::uint16_t> pose_half;  // num_blocks x 135 x 48
  std::vector<double> pose_scale;        // num_blocks x 135

  bool has_half() const { return !pose_half.empty(); }
  const std::uint16_t* pose_half_of(int block) const {
    return pose_half.data() +
           static_cast<std::size_t>(block) * kMeshPoseFeatures * kHandMeshBlockRows;
  }
  const double* pose_scale_of(int block) const {
    return pose_scale.data() + static_cast<std::size_t>(block) * kMeshPoseFeatures;
  }

  const double* rest_of(int block) const {
    return rest.data() + static_cast<std::size_t>(block) * (1 + num_shape) *
                             kHandMeshBlockRows;
  }
  const float* pose_dirs_of(int block) const {
    return pose_dirs.data() +
           static_cast<std::size_t>(block) * kMeshPoseFeatures * kHandMeshBlockRows;
  }
};

// The blocks of `arrays` (sizes already checked: FindHandMeshArraysIssue).
HandMeshBlocks BlockHandMeshArrays(const HandMeshArrays& arrays);

}  // namespace hoikit
