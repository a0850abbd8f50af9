#include "hoikit/geometry/star_mesh.h"

#include <cmath>
#include <numbers>

#include "hoikit/core/error.h"

namespace hoikit {

TriangleMesh StarShapedMesh(
    int rings, int segments,
    const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& point) {
  if (rings < 2 || segments < 3) ThrowUsage("a star-shaped mesh needs >= 2 rings, >= 3 segments");
  const auto at = [&](double theta, double phi) {
    return point(Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                 std::sin(theta) * std::sin(phi), std::cos(theta)));
  };
  const int n = 2 + (rings - 1) * segments;
  TriangleMesh m;
  m.vertices.resize(3, n);
  m.vertices.col(0) = at(0.0, 0.0);
  m.vertices.col(n - 1) = at(std::numbers::pi, 0.0);
  const auto index = [&](int ring, int seg) { return 1 + (ring - 1) * segments + seg % segments; };
  for (int i = 1; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      m.vertices.col(index(i, j)) =
          at(std::numbers::pi * i / rings, 2.0 * std::numbers::pi * j / segments);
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

}  // namespace hoikit
