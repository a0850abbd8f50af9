// Is a triangle mesh the closed, consistently oriented surface of a solid? The edge
// count of every (undirected) edge tells: a closed 2-manifold uses each edge in exactly
// two faces, and a consistent orientation traverses it once in each direction. The
// mass integrals of mesh_mass.h hold only for such a mesh, wound counter-clockwise seen
// from outside (outward normals), so that the enclosed volume is positive.
#pragma once

#include <string>

#include "hoikit/geometry/triangle_mesh.h"

namespace hoikit {

struct MeshTopology {
  int vertices = 0;
  int faces = 0;
  int edges = 0;               // undirected
  int boundary_edges = 0;      // used by one face: a hole
  int non_manifold_edges = 0;  // used by three or more faces
  int inconsistent_edges = 0;  // two faces traverse it in the same direction
  int degenerate_faces = 0;    // a repeated vertex or an index out of range

  bool Closed() const {
    return faces > 0 && boundary_edges == 0 && non_manifold_edges == 0 &&
           degenerate_faces == 0;
  }
  bool ConsistentlyOriented() const { return inconsistent_edges == 0; }
  // "12 faces, 18 edges: 2 boundary, 0 non-manifold, 3 inconsistently oriented".
  std::string Describe() const;
};

MeshTopology CheckMeshTopology(const TriangleMesh& mesh);

struct OrientedMesh {
  TriangleMesh mesh;
  int faces_flipped = 0;
};

// Flips faces so that every edge is traversed once in each direction (a breadth-first
// walk over each connected component), then turns each component so that its normals
// point out of the solid: outward for a component nested in an even number of others
// (an outer surface), inward for one in an odd number (the wall of an inner void),
// decided by the winding number of one of its vertices with respect to the others.
// Error(kBadInput) for a mesh that is not closed or a component that cannot be
// oriented (a one-sided surface).
OrientedMesh RepairOrientation(const TriangleMesh& mesh);

}  // namespace hoikit
