#include "hoikit/testing/meshes.h"

#include <cmath>
#include <numbers>

#include "hoikit/geometry/star_mesh.h"

namespace hoikit::testing {

TriangleMesh Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh m;
  m.vertices.resize(3, 8);
  for (int i = 0; i < 8; ++i) {
    m.vertices.col(i) = Eigen::Vector3d(
        (i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  }
  m.faces.resize(3, 12);
  m.faces << 0, 0, 4, 4, 0, 0, 2, 2, 0, 0, 1, 1,  //
      2, 3, 5, 7, 1, 5, 7, 6, 4, 6, 3, 7,         //
      3, 1, 7, 6, 5, 4, 3, 7, 6, 2, 7, 5;
  return m;
}

TriangleMesh Octahedron(double r) {
  TriangleMesh m;
  m.vertices.resize(3, 6);
  m.vertices << r, -r, 0, 0, 0, 0,  //
      0, 0, r, -r, 0, 0,            //
      0, 0, 0, 0, r, -r;
  m.faces.resize(3, 8);
  // Outward: (+x, +y, +z) etc.
  m.faces << 0, 2, 1, 3, 2, 0, 3, 1,  //
      2, 1, 3, 0, 0, 3, 1, 2,         //
      4, 4, 4, 4, 5, 5, 5, 5;
  return m;
}

TriangleMesh Blob(const Eigen::Vector3d& radii, int rings, int segments, double bump) {
  return StarShapedMesh(rings, segments, [&](const Eigen::Vector3d& u) {
    const double scale =
        1.0 + bump * (u.x() * u.y() + 0.5 * u.z() * u.x() * u.x() + 0.3 * std::pow(u.y(), 3));
    return Eigen::Vector3d(radii.cwiseProduct(u) * scale);
  });
}

}  // namespace hoikit::testing
