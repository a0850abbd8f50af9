#include "hoikit/testing/meshes.h"

#include <cmath>
#include <numbers>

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
  const auto point = [&](double theta, double phi) {
    const Eigen::Vector3d u(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                            std::cos(theta));
    const double scale =
        1.0 + bump * (u.x() * u.y() + 0.5 * u.z() * u.x() * u.x() + 0.3 * std::pow(u.y(), 3));
    return Eigen::Vector3d(radii.cwiseProduct(u) * scale);
  };
  const int n = 2 + (rings - 1) * segments;
  TriangleMesh m;
  m.vertices.resize(3, n);
  m.vertices.col(0) = point(0.0, 0.0);
  m.vertices.col(n - 1) = point(std::numbers::pi, 0.0);
  const auto index = [&](int ring, int seg) { return 1 + (ring - 1) * segments + seg % segments; };
  for (int i = 1; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      m.vertices.col(index(i, j)) =
          point(std::numbers::pi * i / rings, 2.0 * std::numbers::pi * j / segments);
    }
  }
  m.faces.resize(3, 2 * segments * (rings - 1));
  int f = 0;
  for (int j = 0; j < segments; ++j) {
    m.faces.col(f++) = Eigen::Vector3i(0, index(1, j), index(1, j + 1));
    m.faces.col(f++) = Eigen::Vector3i(n - 1, index(rings - 1, j + 1), index(rings - 1, j));
    for (int i = 1; i + 1 < rings; ++i) {
      m.faces.col(f++) = Eigen::Vector3i(index(i, j), index(i + 1, j), index(i + 1, j + 1));
      m.faces.col(f++) = Eigen::Vector3i(index(i, j), index(i + 1, j + 1), index(i, j + 1));
    }
  }
  return m;
}

}  // namespace hoikit::testing
