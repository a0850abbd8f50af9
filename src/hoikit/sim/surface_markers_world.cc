#include "hoikit/sim/surface_markers_world.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "hoikit/core/error.h"
#include "hoikit/core/random.h"
#include "hoikit/geometry/star_mesh.h"

namespace hoikit {
namespace {

// A star-shaped blob: each unit direction u scaled by the semi-axes and by
// 1 + bump * (u_x u_y + 0.5 u_z u_x^2 + 0.3 u_y^3), which has no symmetry.
TriangleMesh IrregularBlob(const Eigen::Vector3d& radii, int rings, int segments,
                           double bump) {
  return StarShapedMesh(rings, segments, [&](const Eigen::Vector3d& u) {
    const double scale =
        1.0 + bump * (u.x() * u.y() + 0.5 * u.z() * u.x() * u.x() + 0.3 * std::pow(u.y(), 3));
    return Eigen::Vector3d(radii.cwiseProduct(u) * scale);
  });
}

// The superellipsoid |x/a|^p + |y/b|^p + |z/c|^p = 1 (a rounded box for large p). The
// UV grid is symmetric under the half-turns about the axes (an even segment count),
// so the mesh is too.
TriangleMesh RoundedBox(const Eigen::Vector3d& half, double p) {
  return StarShapedMesh(24, 32, [&](const Eigen::Vector3d& u) {
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) sum += std::pow(std::abs(u[k]) / half[k], p);
    return Eigen::Vector3d(u * std::pow(sum, -1.0 / p));
  });
}

Eigen::Vector3d GaussianVector(Rng& rng, double sigma) {
  const double x = rng.Normal(), y = rng.Normal(), z = rng.Normal();
  return sigma * Eigen::Vector3d(x, y, z);
}

}  // namespace

void SurfaceMarkersWorldOptions::Check() const {
  const auto& names = ObjectShapeNames();
  if (std::find(names.begin(), names.end(), shape) == names.end()) {
    ThrowUsage("shape must be blob, tool or box (got \"" + shape + "\")");
  }
  if (markers < 1) ThrowUsage("markers must be >= 1");
  if (!(noise >= 0.0)) ThrowUsage("noise must be >= 0 metres");
  if (!(marker_radius >= 0.0)) ThrowUsage("marker_radius must be >= 0 metres");
}

const std::vector<std::string>& ObjectShapeNames() {
  static const std::vector<std::string> names = {"blob", "tool", "box"};
  return names;
}

TriangleMesh ObjectShapeMesh(const std::string& shape) {
  if (shape == "blob") return IrregularBlob({0.05, 0.03, 0.02}, 24, 32, 0.3);
  if (shape == "tool") return IrregularBlob({0.10, 0.025, 0.018}, 24, 48, 0.4);
  if (shape == "box") return RoundedBox({0.04, 0.025, 0.015}, 8.0);
  ThrowUsage("unknown object shape \"" + shape + "\" (blob, tool or box)");
}

SurfaceMarkersWorld MakeSurfaceMarkersWorld(const SurfaceMarkersWorldOptions& options) {
  options.Check();
  Rng rng(options.seed, 0x19);
  SurfaceMarkersWorld world;
  world.mesh = ObjectShapeMesh(options.shape);
  const TriangleMesh& mesh = world.mesh;
  std::vector<double> cumulative(mesh.faces.cols());
  double total = 0.0;
  for (int f = 0; f < mesh.faces.cols(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f));
    total += 0.5 * (mesh.vertices.col(mesh.faces(1, f)) - a)
                       .cross(mesh.vertices.col(mesh.faces(2, f)) - a)
                       .norm();
    cumulative[f] = total;
  }
  // The body's origin within 1 cm of the object's (a tracked body's origin is usually
  // at its markers' centroid), turned arbitrarily (a normalised Gaussian quaternion).
  const double qw = rng.Normal(), qx = rng.Normal(), qy = rng.Normal(), qz = rng.Normal();
  const Eigen::Vector3d offset(rng.Uniform(-0.01, 0.01), rng.Uniform(-0.01, 0.01),
                               rng.Uniform(-0.01, 0.01));
  world.object_from_body = Rigid3d(Eigen::Quaterniond(qw, qx, qy, qz), offset);
  const Rigid3d body_from_object = world.object_from_body.Inverse();
  world.in_object.resize(3, options.markers);
  world.in_body.resize(3, options.markers);
  for (int k = 0; k < options.markers; ++k) {
    const double pick = rng.Uniform(0.0, total);
    const int f = static_cast<int>(
        std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
    const int face = std::min<int>(f, static_cast<int>(mesh.faces.cols()) - 1);
    double u = rng.Uniform(), v = rng.Uniform();
    if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, face));
    const Eigen::Vector3d ab = mesh.vertices.col(mesh.faces(1, face)) - a;
    const Eigen::Vector3d ac = mesh.vertices.col(mesh.faces(2, face)) - a;
    const Eigen::Vector3d normal = ab.cross(ac).normalized();
    world.in_object.col(k) = a + u * ab + v * ac + options.marker_radius * normal;
    world.in_body.col(k) = body_from_object * Eigen::Vector3d(world.in_object.col(k)) +
                           GaussianVector(rng, options.noise);
  }
  return world;
}

}  // namespace hoikit
