#include "hoikit/sim/scene.h"

#include <algorithm>
#include <cmath>

namespace hoikit {
namespace {

// A smooth periodic wave close to sin(x) (period 2 pi, within 0.06): a parabola per
// half period, cheaper than std::sin in the per-pixel texture lookup.
inline double SmoothWave(double x) {
  const double t = x * (0.5 / M_PI);
  const double f = t - std::floor(t);  // [0, 1)
  const double h = f < 0.5 ? f : f - 0.5;
  const double p = 16.0 * h * (0.5 - h);  // 0..1..0 over half a period
  return f < 0.5 ? p : -p;
}

}  // namespace

float Texture::Sample(double u, double v) const {
  for (const MarkerPatch& m : markers) {
    const double du = u - m.u0, dv = v - m.v0;
    if (du >= -m.margin && dv >= -m.margin && du < m.side + m.margin &&
        dv < m.side + m.margin) {
      if (du < 0 || dv < 0 || du >= m.side || dv >= m.side) return white;
      const int col = static_cast<int>(du / m.side * m.cells);
      const int row = static_cast<int>(dv / m.side * m.cells);
      return m.bits[row * m.cells + col] ? white : dark;
    }
  }
  for (const BoardPatch& b : boards) {
    const double du = (u - b.u0) / b.square, dv = (v - b.v0) / b.square;
    if (du >= 0 && dv >= 0 && du < b.cols + 1 && dv < b.rows + 1) {
      const int c = static_cast<int>(du), r = static_cast<int>(dv);
      return ((r + c) % 2 == 0) != b.first_white ? dark : white;
    }
  }
  if (grain == 0.0f) return albedo;
  // Two incommensurate wavelengths (7 cm, 11 cm) give a smooth, non-repeating
  // variation much wider than any marker cell, so it never looks like an edge.
  const double g = SmoothWave(u * 89.0 + 0.3 * SmoothWave(v * 31.0)) * 0.6 +
                   SmoothWave(v * 57.0 + u * 13.0) * 0.4;
  return albedo * static_cast<float>(1.0 + grain * g);
}

Quad Quad::Transformed(const Rigid3d& target_from_source) const {
  Quad q = *this;
  const Eigen::Matrix3d r = target_from_source.RotationMatrix();
  q.origin = target_from_source * origin;
  q.axis_u = r * axis_u;
  q.axis_v = r * axis_v;
  return q;
}

double Scene::Irradiance(const Eigen::Vector3d& point,
                         const Eigen::Vector3d& normal) const {
  double e = ambient;
  for (const PointLight& light : lights) {
    const Eigen::Vector3d d = light.position - point;
    const double dist2 = d.squaredNorm();
    const double cosine = std::abs(normal.dot(d)) / std::sqrt(dist2);
    e += light.power * cosine / std::max(dist2, light_min_distance * light_min_distance);
  }
  return e;
}

Quad CuboidFace(const Eigen::Vector3d& dims, int face) {
  const int axis = face / 2;
  const double sign = (face % 2 == 0) ? 1.0 : -1.0;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  n[axis] = sign;
  Eigen::Vector3d v;
  if (axis == 2) {
    v = sign * Eigen::Vector3d::UnitY();
  } else {
    v = -Eigen::Vector3d::UnitZ();
  }
  const Eigen::Vector3d u = n.cross(v);
  Quad q;
  q.axis_u = u;
  q.axis_v = v;
  q.size_u = std::abs(u.dot(dims));
  q.size_v = std::abs(v.dot(dims));
  const Eigen::Vector3d centre = n.cwiseProduct(dims) / 2.0;
  q.origin = centre - u * q.size_u / 2.0 - v * q.size_v / 2.0;
  return q;
}

void AddCuboid(const Rigid3d& world_from_cuboid, const Eigen::Vector3d& dims,
               const Texture& texture, const std::string& body, Scene* scene,
               std::array<bool, 6> skip) {
  for (int face = 0; face < 6; ++face) {
    if (skip[face]) continue;
    Quad q = CuboidFace(dims, face);
    q.texture = texture;
    q.body = body;
    scene->quads.push_back(q.Transformed(world_from_cuboid));
  }
}

}  // namespace hoikit
