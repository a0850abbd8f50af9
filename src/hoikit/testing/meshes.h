// Small closed test meshes with outward-facing triangles.
#pragma once

#include <Eigen/Core>

#include "hoikit/geometry/triangle_mesh.h"

namespace hoikit::testing {

// Axis-aligned box [lo, hi] as 12 outward-facing triangles (each face split along a
// diagonal, so rays through the diagonals exercise the tie rule).
TriangleMesh Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

// Octahedron |x| + |y| + |z| <= r: rays along z through the origin hit its apexes.
TriangleMesh Octahedron(double r);

}  // namespace hoikit::testing
