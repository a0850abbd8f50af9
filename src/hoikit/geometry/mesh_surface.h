// Closest points on a triangle mesh's surface with a signed distance.
//
// MeshSurface answers "which point of the surface is nearest to p, how far, and is p
// inside" for a fixed mesh. The nearest vertex (a nanoflann KD-tree over the vertices)
// bounds the search: if the nearest vertex is at distance d, the nearest surface point
// x is within d of p, and every vertex of x's triangle is within the triangle's longest
// edge of x, so only the faces around the vertices within d + (longest edge of the
// mesh) of p are tested. The answer is therefore exact (equal to the brute force over
// all faces), and fast when the edges are short compared with the mesh.
//
// The sign is that of the angle-weighted pseudo-normal of the nearest feature (face,
// edge or vertex; Baerentzen & Aanaes 2005), which is exact for closed, consistently
// oriented meshes even when the nearest point is on an edge or a vertex (where the
// face normal alone gives the wrong sign). Units are those of the mesh (metres).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "hoikit/geometry/triangle_mesh.h"

namespace hoikit {

struct SurfacePoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // nearest point on the surface
  // Unit gradient of the signed distance at the query: (p - point) / signed_distance,
  // or the feature's pseudo-normal when p is on the surface (outward).
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  double distance = 0.0;         // |p - point| >= 0, metres
  double signed_distance = 0.0;  // +distance outside, -distance inside
  int face = -1;                 // the face holding `point`
};

class MeshSurface {
 public:
  // Throws hoikit::Error (bad input) when the mesh has no faces or a face names a
  // vertex that does not exist. The mesh is copied.
  explicit MeshSurface(const TriangleMesh& mesh);
  ~MeshSurface();
  MeshSurface(const MeshSurface&) = delete;
  MeshSurface& operator=(const MeshSurface&) = delete;

  const TriangleMesh& mesh() const;
  // IsClosed(mesh): the sign (inside / outside) is only meaningful when true.
  bool closed() const;

  // Unit angle-weighted vertex normals (3 x vertices), outward for a closed mesh.
  const Eigen::Matrix3Xd& vertex_normals() const;
  // The index of the vertex nearest to p (the KD-tree alone: ~1 us, against tens of us
  // for Closest far from the surface, where many faces are candidates). Thread-safe.
  int NearestVertex(const Eigen::Vector3d& p) const;

  // Thread-safe.
  SurfacePoint Closest(const Eigen::Vector3d& p) const;
  // The same answer by testing every face; for tests.
  SurfacePoint ClosestBruteForce(const Eigen::Vector3d& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hoikit
