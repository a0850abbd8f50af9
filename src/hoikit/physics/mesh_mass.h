// Exact mass properties of a uniform solid bounded by a closed, consistently oriented
// triangle mesh (outward normals, counter-clockwise seen from outside).
//
// Method: the solid is the signed sum of the tetrahedra (r0, a, b, c) joining a
// reference point r0 (the mean vertex, which keeps the sums well conditioned for a mesh
// far from the origin) to every face (a, b, c) -- the divergence theorem applied face by
// face, as in Mirtich (1996), "Fast and accurate computation of polyhedral mass
// properties". With D = a . (b x c) (vertices relative to r0) each tetrahedron gives
//     volume D / 6,   first moment D / 24 (a + b + c),
//     second moment ∫ x x^T dV = D / 120 (a a^T + b b^T + c c^T + s s^T), s = a + b + c,
// all exact polynomials of the vertices, so the result is exact up to rounding (a box
// of 12 triangles matches the closed form to ~1e-16 relative; a regular N-gon prism
// matches its own closed form, and differs from the inscribed cylinder by the
// discretisation alone, 1 - N sin(2 pi/N) / (2 pi) in volume).
#pragma once

#include "hoikit/geometry/triangle_mesh.h"
#include "hoikit/physics/mass_properties.h"
#include "hoikit/physics/mesh_topology.h"

namespace hoikit {

struct MeshMassOptions {
  double density_kg_m3 = 1000.0;  // uniform, kg/m^3
  // Repair an inconsistent or inward orientation (RepairOrientation) instead of
  // refusing the mesh. A mesh with holes is refused either way.
  bool repair_orientation = false;

  void Check() const;
};

struct MeshMass {
  MassProperties properties;  // in the mesh's frame
  double volume_m3 = 0.0;
  MeshTopology topology;  // of the mesh as given
  int faces_flipped = 0;  // by the repair (0 without it)
};

// Error(kBadInput), with the counts of MeshTopology::Describe(), for a mesh that is not
// closed, not consistently oriented or oriented inwards (negative volume) -- the last
// two unless options.repair_orientation.
MeshMass MeshMassProperties(const TriangleMesh& mesh, const MeshMassOptions& options);

}  // namespace hoikit
