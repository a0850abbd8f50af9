#include "hoikit/metrics/mesh_inside.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace hoikit {
namespace {

struct P2 {
  double x, y;
};

bool LexLess(const P2& a, const P2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

double Orient(const P2& a, const P2& b, const P2& p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// Edge function of the directed edge u -> v at p, computed on the canonically ordered
// endpoints so both faces sharing the edge see bitwise the same value (negated).
double EdgeFunction(const P2& u, const P2& v, const P2& p) {
  return LexLess(u, v) ? Orient(u, v, p) : -Orient(v, u, p);
}

}  // namespace

InsideTester::InsideTester(const TriangleMesh& mesh) : mesh_(mesh) {
  if (mesh.vertices.cols() == 0 || mesh.faces.cols() == 0) {
    min_ = max_ = Eigen::Vector3d::Zero();
    return;
  }
  min_ = mesh.vertices.rowwise().minCoeff();
  max_ = mesh.vertices.rowwise().maxCoeff();
  const int side = std::clamp(
      static_cast<int>(std::sqrt(static_cast<double>(mesh.faces.cols()))), 1, 512);
  nx_ = ny_ = side;
  cell_x_ = std::max((max_.x() - min_.x()) / nx_, 1e-12);
  cell_y_ = std::max((max_.y() - min_.y()) / ny_, 1e-12);
  cells_.assign(static_cast<std::size_t>(nx_) * ny_, {});
  for (int f = 0; f < mesh.faces.cols(); ++f) {
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& v = mesh.vertices.col(mesh.faces(k, f));
      x0 = std::min(x0, v.x());
      x1 = std::max(x1, v.x());
      y0 = std::min(y0, v.y());
      y1 = std::max(y1, v.y());
    }
    const int i0 = std::clamp(static_cast<int>((x0 - min_.x()) / cell_x_), 0, nx_ - 1);
    const int i1 = std::clamp(static_cast<int>((x1 - min_.x()) / cell_x_), 0, nx_ - 1);
    const int j0 = std::clamp(static_cast<int>((y0 - min_.y()) / cell_y_), 0, ny_ - 1);
    const int j1 = std::clamp(static_cast<int>((y1 - min_.y()) / cell_y_), 0, ny_ - 1);
    for (int i = i0; i <= i1; ++i) {
      for (int j = j0; j <= j1; ++j)
        cells_[static_cast<std::size_t>(i) * ny_ + j].push_back(f);
    }
  }
}

int InsideTester::WindingNumber(const Eigen::Vector3d& p) const {
  if (cells_.empty()) return 0;
  if (p.x() < min_.x() || p.x() > max_.x() || p.y() < min_.y() || p.y() > max_.y() ||
      p.z() > max_.z()) {
    return 0;
  }
  const int i = std::clamp(static_cast<int>((p.x() - min_.x()) / cell_x_), 0, nx_ - 1);
  const int j = std::clamp(static_cast<int>((p.y() - min_.y()) / cell_y_), 0, ny_ - 1);
  const P2 q{p.x(), p.y()};
  int winding = 0;
  for (const int f : cells_[static_cast<std::size_t>(i) * ny_ + j]) {
    const Eigen::Vector3d& a = mesh_.vertices.col(mesh_.faces(0, f));
    const Eigen::Vector3d& b = mesh_.vertices.col(mesh_.faces(1, f));
    const Eigen::Vector3d& c = mesh_.vertices.col(mesh_.faces(2, f));
    const P2 pa{a.x(), a.y()}, pb{b.x(), b.y()}, pc{c.x(), c.y()};
    // Edge functions opposite each vertex: w_a for edge b->c, etc.
    const double wa = EdgeFunction(pb, pc, q);
    const double wb = EdgeFunction(pc, pa, q);
    const double wc = EdgeFunction(pa, pb, q);
    const double area = EdgeFunction(pb, pc, pa);  // twice the signed footprint area
    if (area == 0.0) continue;                     // edge-on: no footprint
    const double sign = area > 0.0 ? 1.0 : -1.0;
    // Inside the footprint of the perturbed point q + (-eta, eps): strictly inside
    // every edge, or on an edge whose canonical direction has the face to its left.
    bool inside = true;
    const P2* ends[3][2] = {{&pb, &pc}, {&pc, &pa}, {&pa, &pb}};
    const double w[3] = {wa, wb, wc};
    for (int e = 0; e < 3 && inside; ++e) {
      const double s = w[e] * sign;
      if (s > 0.0) continue;
      if (s < 0.0) {
        inside = false;
        continue;
      }
      // On the edge's line: the perturbation moves q to the left of the canonical
      // direction, which is inside iff the face lies on that side.
      const bool canonical = LexLess(*ends[e][0], *ends[e][1]);
      // The face lies to the left of u -> v (its own direction) iff sign > 0.
      const bool face_left_of_canonical = canonical ? sign > 0.0 : sign < 0.0;
      inside = face_left_of_canonical;
    }
    if (!inside) continue;
    const double z = (wa * a.z() + wb * b.z() + wc * c.z()) / (wa + wb + wc);
    if (z > p.z()) winding += area > 0.0 ? 1 : -1;
  }
  return winding;
}

double GeneralizedWindingNumber(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  double total = 0.0;
  for (int f = 0; f < mesh.faces.cols(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f)) - p;
    const Eigen::Vector3d b = mesh.vertices.col(mesh.faces(1, f)) - p;
    const Eigen::Vector3d c = mesh.vertices.col(mesh.faces(2, f)) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double det = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(det, den);
  }
  return total / (4.0 * std::numbers::pi);
}

}  // namespace hoikit
