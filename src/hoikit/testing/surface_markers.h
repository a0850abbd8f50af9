// A synthetic object-registration world (seed 003 C.1): markers at random points of a
// mesh's surface (area-weighted), seen in a rigid body's frame with Gaussian noise.
#pragma once

#include <Eigen/Geometry>
#include <random>

#include "hoikit/geometry/rigid3.h"
#include "hoikit/geometry/triangle_mesh.h"
#include "hoikit/testing/random.h"

namespace hoikit::testing {

struct SurfaceMarkers {
  Rigid3d object_from_body;         // the truth
  Eigen::Matrix3Xd in_object;       // noiseless, on the surface (metres)
  Eigen::Matrix3Xd in_body;         // with noise (metres)
};

inline SurfaceMarkers MakeSurfaceMarkers(const TriangleMesh& mesh, int count, double noise,
                                         std::mt19937& rng) {
  std::vector<double> areas(mesh.faces.cols());
  for (int f = 0; f < mesh.faces.cols(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f));
    areas[f] = 0.5 * (mesh.vertices.col(mesh.faces(1, f)) - a)
                         .cross(mesh.vertices.col(mesh.faces(2, f)) - a)
                         .norm();
  }
  std::discrete_distribution<int> pick(areas.begin(), areas.end());
  std::normal_distribution<double> gauss(0.0, noise);
  SurfaceMarkers out;
  // The body's origin near the object (a tracked body's origin is usually at its
  // markers' centroid), turned arbitrarily.
  out.object_from_body = Rigid3d(RandomRotation(rng), RandomPoints(rng, 1, 0.01).col(0));
  const Rigid3d body_from_object = out.object_from_body.Inverse();
  out.in_object.resize(3, count);
  out.in_body.resize(3, count);
  for (int k = 0; k < count; ++k) {
    const int f = pick(rng);
    double u = Uniform(rng, 0, 1), v = Uniform(rng, 0, 1);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f));
    out.in_object.col(k) = a + u * (mesh.vertices.col(mesh.faces(1, f)) - a) +
                           v * (mesh.vertices.col(mesh.faces(2, f)) - a);
    out.in_body.col(k) = body_from_object * Eigen::Vector3d(out.in_object.col(k)) +
                         Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
  }
  return out;
}

// `pose` turned by `angle` (radians) about a random axis through the object origin and
// moved by `shift` (metres) in a random direction, both in the object frame.
inline Rigid3d PerturbPose(const Rigid3d& object_from_body, double angle, double shift,
                           std::mt19937& rng) {
  const Rigid3d delta(Eigen::Quaterniond(Eigen::AngleAxisd(angle, RandomUnitVector(rng))),
                      shift * RandomUnitVector(rng));
  return delta * object_from_body;
}

}  // namespace hoikit::testing
