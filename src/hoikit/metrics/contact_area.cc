#include "hoikit/metrics/contact_area.h"

#include <Eigen/Geometry>

#include "hoikit/metrics/mesh_inside.h"
#include "hoikit/metrics/nearest_neighbor.h"

namespace hoikit {

double ContactArea(const TriangleMesh& hand, const TriangleMesh& object,
                   double contact_distance) {
  Eigen::VectorXd vertex_area = Eigen::VectorXd::Zero(hand.vertices.cols());
  for (int f = 0; f < hand.faces.cols(); ++f) {
    const Eigen::Vector3d a = hand.vertices.col(hand.faces(0, f));
    const Eigen::Vector3d b = hand.vertices.col(hand.faces(1, f));
    const Eigen::Vector3d c = hand.vertices.col(hand.faces(2, f));
    const double third = (b - a).cross(c - a).norm() / 6.0;
    for (int k = 0; k < 3; ++k) vertex_area[hand.faces(k, f)] += third;
  }
  const PointIndex index(object.vertices);
  const InsideTester inside(object);
  double area = 0.0;
  for (Eigen::Index v = 0; v < hand.vertices.cols(); ++v) {
    const Eigen::Vector3d p = hand.vertices.col(v);
    if (index.AnyWithin(p, contact_distance) || inside.Contains(p)) area += vertex_area[v];
  }
  return area;
}

}  // namespace hoikit
