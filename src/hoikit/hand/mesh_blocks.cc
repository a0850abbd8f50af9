#include "hoikit/hand/mesh_blocks.h"

#include <algorithm>
#include <cmath>

#include "hoikit/hand/mesh_model.h"
#include "hoikit/hand/pose_dirs_half.h"

namespace hoikit {
namespace {

// The halves of one block's feature p with scale `scale`, or false when a value is not
// exactly scale times a half.
bool EncodeGroup(const float* values, double scale, std::uint16_t* bits) {
  for (int r = 0; r < kHandMeshBlockRows; ++r) {
    if (!EncodeHalf(values[r] / scale, bits + r)) return false;
  }
  return true;
}

// Fills pose_half and pose_scale when every group of 48 floats is a power of two times
// halves: the scale from the group's largest magnitude 2^e as RoundPoseDirsToHalf
// chose it (2^(e - 14)), or half that (when rounding carried the largest up to 2^(e+1)).
void EncodeHalfBlocks(HandMeshBlocks* b) {
  b->pose_half.assign(b->pose_dirs.size(), 0);
  b->pose_scale.assign(static_cast<std::size_t>(b->num_blocks) * kMeshPoseFeatures, 1.0);
  for (std::size_t g = 0; g < b->pose_scale.size(); ++g) {
    const float* values = b->pose_dirs.data() + g * kHandMeshBlockRows;
    std::uint16_t* bits = b->pose_half.data() + g * kHandMeshBlockRows;
    double largest = 0.0;
    for (int r = 0; r < kHandMeshBlockRows; ++r)
      largest = std::max(largest, std::fabs(static_cast<double>(values[r])));
    if (largest == 0.0) continue;  // zeros, scale 1
    const double scale = std::ldexp(1.0, std::ilogb(largest) - 14);
    if (EncodeGroup(values, scale, bits)) {
      b->pose_scale[g] = scale;
    } else if (EncodeGroup(values, 0.5 * scale, bits)) {
      b->pose_scale[g] = 0.5 * scale;
    } else {
      b->pose_half.clear();
      b->pose_scale.clear();
      return;
    }
  }
}

}  // namespace

HandMeshBlocks BlockHandMeshArrays(const HandMeshArrays& a) {
  HandMeshBlocks b;
  const int rows = 3 * a.num_vertices();
  b.num_shape = a.num_shape();
  b.num_blocks = (a.num_vertices() + kHandMeshBlockVertices - 1) / kHandMeshBlockVertices;
  const std::size_t rest_rows = 1 + b.num_shape;
  b.rest.assign(b.num_blocks * rest_rows * kHandMeshBlockRows, 0.0);
  b.pose_dirs.assign(
      static_cast<std::size_t>(b.num_blocks) * kMeshPoseFeatures * kHandMeshBlockRows,
      0.0f);
  for (int block = 0; block < b.num_blocks; ++block) {
    double* rest = b.rest.data() + block * rest_rows * kHandMeshBlockRows;
    float* pose = b.pose_dirs.data() +
                  static_cast<std::size_t>(block) * kMeshPoseFeatures * kHandMeshBlockRows;
    for (int r = 0; r < kHandMeshBlockRows; ++r) {
      const int row = block * kHandMeshBlockRows + r;  // 3 v + k
      if (row >= rows) break;                          // the padding stays zero
      rest[r] = a.template_vertices(row % 3, row / 3);
      for (int s = 0; s < b.num_shape; ++s) {
        rest[(1 + s) * kHandMeshBlockRows + r] = a.shape_dirs(row, s);
      }
      for (int p = 0; p < kMeshPoseFeatures; ++p) {
        pose[p * kHandMeshBlockRows + r] = a.pose_dirs(row, p);
      }
    }
  }
  EncodeHalfBlocks(&b);
  return b;
}

}  // namespace hoikit
