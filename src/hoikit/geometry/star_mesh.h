// Closed meshes of star-shaped surfaces: a UV sphere whose vertex in the unit direction
// u sits at point(u). With point(u) = r(u) u for a positive r, the mesh is closed and
// its triangles face outwards (counter-clockwise seen from outside).
#pragma once

#include <Eigen/Core>
#include <functional>

#include "hoikit/geometry/triangle_mesh.h"

namespace hoikit {

// `rings` latitude bands (>= 2) and `segments` longitudes (>= 3): 2 + (rings - 1) *
// segments vertices, 2 * segments * (rings - 1) faces.
TriangleMesh StarShapedMesh(int rings, int segments,
                            const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& point);

}  // namespace hoikit
