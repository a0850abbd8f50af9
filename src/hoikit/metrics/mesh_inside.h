// Inside tests against a triangle mesh.
//
// InsideTester is exact for closed meshes: it casts a ray from each query point along
// +z and sums the signed crossings (the winding number). Each triangle's footprint in
// the xy plane is tested with edge functions evaluated on canonically ordered edge
// endpoints and a tie rule equivalent to a symbolic perturbation of the query point, so
// a ray through a shared edge or vertex is counted exactly once per sheet of surface,
// never twice or zero times. A 2D bucket grid of triangle footprints keeps each query
// to the few triangles above it.
//
// GeneralizedWindingNumber is the solid-angle sum (Jacobson et al. 2013): slower,
// O(faces) per query, and meaningful for meshes with holes too; used as a reference.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hoikit/geometry/triangle_mesh.h"

namespace hoikit {

class InsideTester {
 public:
  explicit InsideTester(const TriangleMesh& mesh);

  // Winding number of the mesh around `p` (0 outside a closed mesh, +-1 inside).
  int WindingNumber(const Eigen::Vector3d& p) const;
  bool Contains(const Eigen::Vector3d& p) const { return WindingNumber(p) != 0; }

  // Bounding box of the mesh.
  const Eigen::Vector3d& min() const { return min_; }
  const Eigen::Vector3d& max() const { return max_; }

 private:
  const TriangleMesh& mesh_;
  Eigen::Vector3d min_, max_;
  int nx_ = 0, ny_ = 0;
  double cell_x_ = 1.0, cell_y_ = 1.0;
  std::vector<std::vector<int>> cells_;  // face indices per xy cell
};

double GeneralizedWindingNumber(const TriangleMesh& mesh, const Eigen::Vector3d& p);

}  // namespace hoikit
