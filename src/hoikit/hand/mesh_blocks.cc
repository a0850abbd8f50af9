#include "hoikit/hand/mesh_blocks.h"

#include "hoikit/hand/mesh_model.h"

namespace hoikit {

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
  return b;
}

}  // namespace hoikit
