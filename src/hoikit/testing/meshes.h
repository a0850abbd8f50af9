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

// A closed UV sphere of `rings` latitude bands and `segments` longitudes, scaled to the
// semi-axes `radii` (metres) and, with bump > 0, made irregular by scaling each
// unit-sphere direction u by 1 + bump * (u_x u_y + 0.5 u_z u_x^2 + 0.3 u_y^3): a
// star-shaped mesh without symmetries (bump 0 gives the ellipsoid).
TriangleMesh Blob(const Eigen::Vector3d& radii, int rings, int segments,
                  double bump = 0.0);

}  // namespace hoikit::testing
