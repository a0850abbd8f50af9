#include "hoikit/physics/mesh_topology.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <queue>
#include <utility>
#include <vector>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

using Edge = std::pair<int, int>;  // (smaller, larger) vertex index

struct EdgeUse {
  int face;
  bool forward;  // the face traverses smaller -> larger
};

bool Degenerate(const TriangleMesh& mesh, int f) {
  const int n = static_cast<int>(mesh.vertices.cols());
  const int a = mesh.faces(0, f), b = mesh.faces(1, f), c = mesh.faces(2, f);
  return a < 0 || b < 0 || c < 0 || a >= n || b >= n || c >= n || a == b || b == c ||
         a == c;
}

std::map<Edge, std::vector<EdgeUse>> EdgeUses(const TriangleMesh& mesh) {
  std::map<Edge, std::vector<EdgeUse>> uses;
  for (int f = 0; f < mesh.faces.cols(); ++f) {
    if (Degenerate(mesh, f)) continue;
    for (int k = 0; k < 3; ++k) {
      const int u = mesh.faces(k, f), v = mesh.faces((k + 1) % 3, f);
      uses[{std::min(u, v), std::max(u, v)}].push_back({f, u < v});
    }
  }
  return uses;
}

// Signed volume enclosed by the faces listed (6x the sum of signed tetrahedra).
double SignedVolume6(const TriangleMesh& mesh, const std::vector<int>& faces,
                     const Eigen::Vector3d& origin) {
  double v6 = 0;
  for (const int f : faces) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f)) - origin;
    const Eigen::Vector3d b = mesh.vertices.col(mesh.faces(1, f)) - origin;
    const Eigen::Vector3d c = mesh.vertices.col(mesh.faces(2, f)) - origin;
    v6 += a.dot(b.cross(c));
  }
  return v6;
}

// Winding number of p with respect to the (outward-oriented) faces: the sum of their
// solid angles (Van Oosterom and Strackee, 1983) over 4 pi; 1 inside, 0 outside.
double WindingNumber(const TriangleMesh& mesh, const std::vector<int>& faces,
                     const Eigen::Vector3d& p) {
  double omega = 0;
  for (const int f : faces) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f)) - p;
    const Eigen::Vector3d b = mesh.vertices.col(mesh.faces(1, f)) - p;
    const Eigen::Vector3d c = mesh.vertices.col(mesh.faces(2, f)) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    omega += 2 * std::atan2(num, den);
  }
  return omega / (4 * std::numbers::pi);
}

}  // namespace

std::string MeshTopology::Describe() const {
  return std::to_string(faces) + " faces, " + std::to_string(edges) +
         " edges: " + std::to_string(boundary_edges) + " boundary, " +
         std::to_string(non_manifold_edges) + " non-manifold, " +
         std::to_string(inconsistent_edges) + " inconsistently oriented, " +
         std::to_string(degenerate_faces) + " degenerate faces";
}

MeshTopology CheckMeshTopology(const TriangleMesh& mesh) {
  MeshTopology t;
  t.vertices = static_cast<int>(mesh.vertices.cols());
  t.faces = static_cast<int>(mesh.faces.cols());
  for (int f = 0; f < t.faces; ++f) t.degenerate_faces += Degenerate(mesh, f) ? 1 : 0;
  for (const auto& [edge, uses] : EdgeUses(mesh)) {
    ++t.edges;
    if (uses.size() == 1) ++t.boundary_edges;
    if (uses.size() > 2) ++t.non_manifold_edges;
    if (uses.size() == 2 && uses[0].forward == uses[1].forward) ++t.inconsistent_edges;
  }
  return t;
}

OrientedMesh RepairOrientation(const TriangleMesh& mesh) {
  const MeshTopology topology = CheckMeshTopology(mesh);
  if (!topology.Closed()) {
    ThrowBadInput("the mesh is not closed (" + topology.Describe() +
                  "); its orientation cannot be repaired");
  }
  const int num_faces = topology.faces;
  // Neighbours across each edge, and whether the pair traverses it the same way.
  std::vector<std::vector<std::pair<int, bool>>> neighbours(num_faces);
  for (const auto& [edge, uses] : EdgeUses(mesh)) {
    const bool same = uses[0].forward == uses[1].forward;
    neighbours[uses[0].face].push_back({uses[1].face, same});
    neighbours[uses[1].face].push_back({uses[0].face, same});
  }
  std::vector<int> flip(num_faces, -1);  // -1 unvisited, 0 keep, 1 flip
  std::vector<std::vector<int>> components;
  for (int seed = 0; seed < num_faces; ++seed) {
    if (flip[seed] >= 0) continue;
    components.emplace_back();
    std::queue<int> open;
    flip[seed] = 0;
    open.push(seed);
    while (!open.empty()) {
      const int f = open.front();
      open.pop();
      components.back().push_back(f);
      for (const auto& [g, same] : neighbours[f]) {
        const int wanted = same ? 1 - flip[f] : flip[f];
        if (flip[g] < 0) {
          flip[g] = wanted;
          open.push(g);
        } else if (flip[g] != wanted) {
          ThrowBadInput(
              "the mesh has a one-sided (non-orientable) component; it is not "
              "the surface of a solid");
        }
      }
    }
  }
  OrientedMesh out{mesh, 0};
  auto flip_face = [&out](int f) {
    std::swap(out.mesh.faces(1, f), out.mesh.faces(2, f));
  };
  for (int f = 0; f < num_faces; ++f) {
    if (flip[f] == 1) flip_face(f);
  }
  // Each component outward first, then nested ones turned by their depth.
  const Eigen::Vector3d origin = mesh.vertices.rowwise().mean();
  for (const std::vector<int>& faces : components) {
    if (SignedVolume6(out.mesh, faces, origin) < 0) {
      for (const int f : faces) flip_face(f);
    }
  }
  std::vector<int> depth(components.size(), 0);
  for (std::size_t i = 0; i < components.size(); ++i) {
    const Eigen::Vector3d p = out.mesh.vertices.col(out.mesh.faces(0, components[i][0]));
    for (std::size_t j = 0; j < components.size(); ++j) {
      if (i != j && WindingNumber(out.mesh, components[j], p) > 0.5) ++depth[i];
    }
  }
  for (std::size_t i = 0; i < components.size(); ++i) {
    if (depth[i] % 2 == 1) {
      for (const int f : components[i]) flip_face(f);
    }
  }
  for (int f = 0; f < num_faces; ++f) {
    if (out.mesh.faces(1, f) != mesh.faces(1, f)) ++out.faces_flipped;
  }
  return out;
}

}  // namespace hoikit
