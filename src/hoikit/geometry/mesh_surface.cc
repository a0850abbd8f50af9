#include "hoikit/geometry/mesh_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <Eigen/Geometry>
#include <nanoflann.hpp>
#include <string>
#include <utility>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

// nanoflann's dataset interface over the mesh vertices.
struct VertexCloud {
  const Eigen::Matrix3Xd* points = nullptr;
  std::size_t kdtree_get_point_count() const { return points->cols(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)(dim, i); }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using VertexTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<double, VertexCloud>, VertexCloud, 3, unsigned>;

// Which feature of triangle (v0, v1, v2) holds the closest point.
enum class Feature { kFace, kVertex, kEdge };
struct TrianglePoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Feature feature = Feature::kFace;
  int index = 0;  // vertex k, or edge k = (v_k, v_{k+1})
};

// Closest point to p on triangle abc by its Voronoi regions (Ericson, Real-Time
// Collision Detection §5.1.5), with the region it falls in.
TrianglePoint ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, Feature::kVertex, 0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, Feature::kVertex, 1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    return {a + ab * (d1 / (d1 - d3)), Feature::kEdge, 0};
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, Feature::kVertex, 2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    return {a + ac * (d2 / (d2 - d6)), Feature::kEdge, 2};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return {b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))), Feature::kEdge, 1};
  }
  const double denom = 1.0 / (va + vb + vc);
  return {a + ab * (vb * denom) + ac * (vc * denom), Feature::kFace, 0};
}

}  // namespace

struct MeshSurface::Impl {
  TriangleMesh mesh;
  bool closed = false;
  VertexCloud cloud;
  std::unique_ptr<VertexTree> tree;
  double longest_edge = 0.0;
  std::vector<std::vector<int>> vertex_faces;
  Eigen::Matrix3Xd face_normals;    // unit
  Eigen::Matrix3Xd vertex_normals;  // angle-weighted, unit
  std::vector<Eigen::Matrix3d> edge_normals;  // per face, column k = edge (v_k, v_k+1)

  TrianglePoint OnFace(int f, const Eigen::Vector3d& p) const {
    return ClosestOnTriangle(p, mesh.vertices.col(mesh.faces(0, f)),
                             mesh.vertices.col(mesh.faces(1, f)),
                             mesh.vertices.col(mesh.faces(2, f)));
  }

  SurfacePoint Answer(int f, const TrianglePoint& t, const Eigen::Vector3d& p) const {
    Eigen::Vector3d normal = face_normals.col(f);
    switch (t.feature) {
      case Feature::kFace: break;
      case Feature::kVertex: normal = vertex_normals.col(mesh.faces(t.index, f)); break;
      case Feature::kEdge: normal = edge_normals[f].col(t.index); break;
    }
    SurfacePoint out;
    out.point = t.point;
    out.face = f;
    const Eigen::Vector3d d = p - t.point;
    out.distance = d.norm();
    const bool inside = normal.dot(d) < 0.0;
    out.signed_distance = inside ? -out.distance : out.distance;
    out.direction = out.distance > 1e-15 ? Eigen::Vector3d(d / out.signed_distance)
                                         : normal;
    return out;
  }
};

MeshSurface::MeshSurface(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.mesh = mesh;
  const int n = static_cast<int>(mesh.vertices.cols());
  const int faces = static_cast<int>(mesh.faces.cols());
  if (faces == 0) ThrowBadInput("the mesh has no faces");
  if (mesh.faces.minCoeff() < 0 || mesh.faces.maxCoeff() >= n) {
    ThrowBadInput("a face names a vertex the mesh does not have (" + std::to_string(n) +
                  " vertices)");
  }
  m.closed = IsClosed(mesh);
  m.vertex_faces.resize(n);
  m.face_normals.resize(3, faces);
  m.vertex_normals.setZero(3, n);
  m.edge_normals.resize(faces);
  std::map<std::pair<int, int>, Eigen::Vector3d> edge_sums;
  for (int f = 0; f < faces; ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f));
    const Eigen::Vector3d b = mesh.vertices.col(mesh.faces(1, f));
    const Eigen::Vector3d c = mesh.vertices.col(mesh.faces(2, f));
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const double area2 = cross.norm();
    const Eigen::Vector3d normal =
        area2 > 0.0 ? Eigen::Vector3d(cross / area2) : Eigen::Vector3d::Zero();
    m.face_normals.col(f) = normal;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.faces(k, f);
      const int u = mesh.faces((k + 1) % 3, f);
      const int w = mesh.faces((k + 2) % 3, f);
      m.vertex_faces[v].push_back(f);
      const Eigen::Vector3d e1 = mesh.vertices.col(u) - mesh.vertices.col(v);
      const Eigen::Vector3d e2 = mesh.vertices.col(w) - mesh.vertices.col(v);
      m.longest_edge = std::max(m.longest_edge, e1.norm());
      const double denom = e1.norm() * e2.norm();
      const double angle =
          denom > 0.0 ? std::acos(std::clamp(e1.dot(e2) / denom, -1.0, 1.0)) : 0.0;
      m.vertex_normals.col(v) += angle * normal;
      // Eigen's default constructor leaves a vector uninitialised: insert zero first.
      edge_sums.try_emplace({std::min(u, v), std::max(u, v)}, Eigen::Vector3d::Zero())
          .first->second += normal;
    }
  }
  for (int v = 0; v < n; ++v) {
    const double norm = m.vertex_normals.col(v).norm();
    if (norm > 0.0) m.vertex_normals.col(v) /= norm;
  }
  for (int f = 0; f < faces; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.faces(k, f), u = mesh.faces((k + 1) % 3, f);
      const Eigen::Vector3d sum = edge_sums[{std::min(u, v), std::max(u, v)}];
      const double norm = sum.norm();
      m.edge_normals[f].col(k) = norm > 0.0 ? Eigen::Vector3d(sum / norm) : sum;
    }
  }
  m.cloud.points = &m.mesh.vertices;
  m.tree = std::make_unique<VertexTree>(3, m.cloud,
                                        nanoflann::KDTreeSingleIndexAdaptorParams(16));
  m.tree->buildIndex();
}

MeshSurface::~MeshSurface() = default;

const TriangleMesh& MeshSurface::mesh() const { return impl_->mesh; }
bool MeshSurface::closed() const { return impl_->closed; }

const Eigen::Matrix3Xd& MeshSurface::vertex_normals() const {
  return impl_->vertex_normals;
}

int MeshSurface::NearestVertex(const Eigen::Vector3d& p) const {
  unsigned nearest = 0;
  double nearest_sq = 0.0;
  nanoflann::KNNResultSet<double, unsigned> knn(1);
  knn.init(&nearest, &nearest_sq);
  impl_->tree->findNeighbors(knn, p.data(), nanoflann::SearchParams());
  return static_cast<int>(nearest);
}

SurfacePoint MeshSurface::Closest(const Eigen::Vector3d& p) const {
  const Impl& m = *impl_;
  unsigned nearest = 0;
  double nearest_sq = 0.0;
  nanoflann::KNNResultSet<double, unsigned> knn(1);
  knn.init(&nearest, &nearest_sq);
  m.tree->findNeighbors(knn, p.data(), nanoflann::SearchParams());
  // Widened a little so that rounding never drops the face that holds the answer.
  const double radius = (std::sqrt(nearest_sq) + m.longest_edge) * (1.0 + 1e-9) + 1e-12;
  std::vector<std::pair<unsigned, double>> near;
  m.tree->radiusSearch(p.data(), radius * radius, near, nanoflann::SearchParams(32, 0, false));
  std::vector<int> faces;
  for (const auto& [v, d2] : near) {
    faces.insert(faces.end(), m.vertex_faces[v].begin(), m.vertex_faces[v].end());
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  double best = std::numeric_limits<double>::infinity();
  int best_face = -1;
  TrianglePoint best_point;
  for (int f : faces) {
    const TrianglePoint t = m.OnFace(f, p);
    const double d2 = (t.point - p).squaredNorm();
    if (d2 < best) {
      best = d2;
      best_face = f;
      best_point = t;
    }
  }
  if (best_face < 0) return ClosestBruteForce(p);  // an isolated vertex was nearest
  return m.Answer(best_face, best_point, p);
}

SurfacePoint MeshSurface::ClosestBruteForce(const Eigen::Vector3d& p) const {
  const Impl& m = *impl_;
  double best = std::numeric_limits<double>::infinity();
  int best_face = 0;
  TrianglePoint best_point;
  for (int f = 0; f < m.mesh.faces.cols(); ++f) {
    const TrianglePoint t = m.OnFace(f, p);
    const double d2 = (t.point - p).squaredNorm();
    if (d2 < best) {
      best = d2;
      best_face = f;
      best_point = t;
    }
  }
  return m.Answer(best_face, best_point, p);
}

}  // namespace hoikit
