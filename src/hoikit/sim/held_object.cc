#include "hoikit/sim/held_object.h"

#include <cmath>
#include <numbers>

namespace hoikit {

TriangleMesh SphereMesh(double radius, int rings, int segments) {
  TriangleMesh mesh;
  const int num_vertices = 2 + (rings - 1) * segments;
  mesh.vertices.resize(3, num_vertices);
  mesh.vertices.col(0) = Eigen::Vector3d(0.0, 0.0, radius);
  mesh.vertices.col(num_vertices - 1) = Eigen::Vector3d(0.0, 0.0, -radius);
  for (int r = 1; r < rings; ++r) {
    const double polar = std::numbers::pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double azimuth = 2.0 * std::numbers::pi * s / segments;
      mesh.vertices.col(1 + (r - 1) * segments + s) =
          radius * Eigen::Vector3d(std::sin(polar) * std::cos(azimuth),
                                   std::sin(polar) * std::sin(azimuth), std::cos(polar));
    }
  }
  const auto at = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  std::vector<Eigen::Vector3i> faces;
  for (int s = 0; s < segments; ++s) {
    faces.emplace_back(0, at(1, s), at(1, s + 1));
    faces.emplace_back(num_vertices - 1, at(rings - 1, s + 1), at(rings - 1, s));
    for (int r = 1; r + 1 < rings; ++r) {
      faces.emplace_back(at(r, s), at(r + 1, s), at(r + 1, s + 1));
      faces.emplace_back(at(r, s), at(r + 1, s + 1), at(r, s + 1));
    }
  }
  mesh.faces.resize(3, static_cast<Eigen::Index>(faces.size()));
  for (std::size_t f = 0; f < faces.size(); ++f) mesh.faces.col(f) = faces[f];
  return mesh;
}

namespace {

double NearestVertex(const Eigen::Matrix3Xd& vertices, const Eigen::Vector3d& p) {
  return (vertices.colwise() - p).colwise().norm().minCoeff();
}

}  // namespace

HeldObject PlaceHeldObject(
    double radius, const std::vector<Eigen::Matrix3Xd>& vertices,
    const std::vector<std::array<Eigen::Vector3d, kNumHandKeypoints>>& keypoints,
    const std::vector<Eigen::Matrix3d>& rotations) {
  HeldObject object;
  object.mesh = SphereMesh(radius, 16, 32);
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    const auto& p = keypoints[k];
    const Eigen::Vector3d palm = (p[0] + p[5] + p[9] + p[13] + p[17]) / 5.0;
    Eigen::Vector3d normal = (p[5] - p[0]).cross(p[17] - p[0]).normalized();
    const Eigen::Vector3d tips = (p[4] + p[8] + p[12] + p[16] + p[20]) / 5.0;
    if (normal.dot(tips - palm) < 0.0) normal = -normal;
    // The nearest vertex grows from inside the hand to far away along the normal: the
    // first distance where it reaches the radius, by bisection.
    double inside = 0.0, outside = 0.3;
    for (int i = 0; i < 40; ++i) {
      const double t = 0.5 * (inside + outside);
      (NearestVertex(vertices[k], palm + t * normal) < radius ? inside : outside) = t;
    }
    Rigid3d pose;
    pose.rotation = Eigen::Quaterniond(rotations[k]);
    pose.translation = palm + outside * normal;
    object.rig_from_object.push_back(pose);
  }
  return object;
}

}  // namespace hoikit
