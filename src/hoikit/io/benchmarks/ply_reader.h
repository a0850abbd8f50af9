// PLY meshes (ASCII and binary little-endian), as BOP's models and most scanned
// objects are stored: the vertex element's x, y, z (any numeric type) and the face
// element's vertex index list (polygons are fanned into triangles). Other properties
// are skipped.
#pragma once

#include <string>

#include "hoikit/geometry/triangle_mesh.h"

namespace hoikit {

// Throws Error(kBadInput) with the file and the offending header line or element.
// `scale` multiplies the coordinates (1e-3 for BOP's millimetres).
TriangleMesh ReadPly(const std::string& path, double scale = 1.0);

}  // namespace hoikit
