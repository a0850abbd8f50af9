// Shared helpers for the metrics tests: random point sets and closed test meshes.
#pragma once

#include <Eigen/Core>
#include <random>

#include "hoikit/geometry/triangle_mesh.h"

namespace hoikit::testing {

inline Eigen::Matrix3Xd RandomPoints(std::mt19937& rng, int n, double scale = 0.1) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::Matrix3Xd p(3, n);
  for (int i = 0; i < n; ++i) p.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return p;
}

// Axis-aligned box [lo, hi] as 12 outward-facing triangles (each face split along a
// diagonal, so rays through the diagonals exercise the tie rule).
inline TriangleMesh Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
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

// Octahedron |x| + |y| + |z| <= r: rays along z through the origin hit its apexes.
inline TriangleMesh Octahedron(double r) {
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

}  // namespace hoikit::testing
