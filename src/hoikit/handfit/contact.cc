#include "hoikit/handfit/contact.h"

#include <Eigen/Geometry>
#include <limits>

#include "hoikit/core/error.h"
#include "hoikit/geometry/mesh_surface.h"

namespace hoikit {

ObjectSurface PlaceObjectSurface(const TriangleMesh& mesh, const Eigen::Matrix3d& rotation,
                                 const Eigen::Vector3d& translation) {
  if (!IsClosed(mesh)) {
    ThrowBadInput("the object mesh is not closed (penetration needs an inside)", {},
                  "close its holes, or fit without the object");
  }
  ObjectSurface surface;
  surface.vertices = (rotation * mesh.vertices).colwise() + translation;
  Eigen::Matrix3Xd normals = Eigen::Matrix3Xd::Zero(3, mesh.vertices.cols());
  for (Eigen::Index f = 0; f < mesh.faces.cols(); ++f) {
    const Eigen::Vector3d a = surface.vertices.col(mesh.faces(0, f));
    const Eigen::Vector3d b = surface.vertices.col(mesh.faces(1, f));
    const Eigen::Vector3d c = surface.vertices.col(mesh.faces(2, f));
    const Eigen::Vector3d area_normal = (b - a).cross(c - a);  // twice the area
    for (int k = 0; k < 3; ++k) normals.col(mesh.faces(k, f)) += area_normal;
  }
  for (Eigen::Index v = 0; v < normals.cols(); ++v) {
    const double n = normals.col(v).norm();
    normals.col(v) = n > 0.0 ? Eigen::Vector3d(normals.col(v) / n) : Eigen::Vector3d::UnitZ();
  }
  surface.normals = std::move(normals);
  surface.faces = mesh.faces;
  return surface;
}

std::vector<TipContact> FindTipContacts(const Eigen::Matrix3Xd& hand_vertices,
                                        const std::array<int, kMeshTips>& tips,
                                        const ObjectSurface& object, double radius) {
  std::vector<TipContact> contacts;
  if (object.faces.cols() == 0) return contacts;
  const MeshSurface surface(TriangleMesh{object.vertices, object.faces});
  for (const int v : tips) {
    const SurfacePoint closest = surface.Closest(hand_vertices.col(v));
    if (closest.distance > radius) continue;
    // The signed distance's gradient: the face normal inside a face, the pseudo-normal
    // on an edge or a vertex (mesh_surface.h).
    contacts.push_back({v, closest.point, closest.direction});
  }
  return contacts;
}

std::vector<ContactPair> FindContactPairs(const Eigen::Matrix3Xd& hand_vertices,
                                          const ObjectSurface& object, double max_distance,
                                          double attraction_radius) {
  std::vector<ContactPair> pairs;
  const double max2 = max_distance * max_distance;
  for (Eigen::Index v = 0; v < hand_vertices.cols(); ++v) {
    double best = std::numeric_limits<double>::infinity();
    Eigen::Index best_index = -1;
    for (Eigen::Index o = 0; o < object.vertices.cols(); ++o) {
      const double d2 = (object.vertices.col(o) - hand_vertices.col(v)).squaredNorm();
      if (d2 < best) {
        best = d2;
        best_index = o;
      }
    }
    if (best_index < 0 || best > max2) continue;
    ContactPair pair;
    pair.hand_vertex = static_cast<int>(v);
    pair.object_point = object.vertices.col(best_index);
    pair.object_normal = object.normals.col(best_index);
    pair.attract = best < attraction_radius * attraction_radius;
    pairs.push_back(pair);
  }
  return pairs;
}

double PenetrationSum(const Eigen::Matrix3Xd& hand_vertices,
                      const std::vector<ContactPair>& pairs) {
  double sum = 0.0;
  for (const ContactPair& p : pairs) {
    const double depth =
        -p.object_normal.dot(hand_vertices.col(p.hand_vertex) - p.object_point);
    sum += std::max(depth, 0.0);
  }
  return sum;
}

double PenetrationVolume(const Eigen::Matrix3Xd& hand_vertices,
                         const Eigen::Matrix3Xi& hand_faces, const ObjectSurface& object,
                         double max_distance) {
  const std::vector<ContactPair> pairs =
      FindContactPairs(hand_vertices, object, max_distance, 0.0);
  if (pairs.empty()) return 0.0;
  Eigen::VectorXd area = Eigen::VectorXd::Zero(hand_vertices.cols());
  for (Eigen::Index f = 0; f < hand_faces.cols(); ++f) {
    const Eigen::Vector3d a = hand_vertices.col(hand_faces(0, f));
    const Eigen::Vector3d b = hand_vertices.col(hand_faces(1, f));
    const Eigen::Vector3d c = hand_vertices.col(hand_faces(2, f));
    const double third = (b - a).cross(c - a).norm() / 6.0;
    for (int k = 0; k < 3; ++k) area(hand_faces(k, f)) += third;
  }
  double volume = 0.0;
  for (const ContactPair& p : pairs) {
    const double depth =
        -p.object_normal.dot(hand_vertices.col(p.hand_vertex) - p.object_point);
    volume += std::max(depth, 0.0) * area(p.hand_vertex);
  }
  return volume;
}

}  // namespace hoikit
