// Seed 003 C.1, Eq. 1-2: the per-marker loss of an object pose and the markers it
// selects. For a marker at x = object_from_body * q (object frame, metres) with signed
// distance s to the surface (MeshSurface; negative inside) less the marker radius:
//   contact L_c = |s|, penetration L_p = max(-s, 0), loss L_c + L_p
// (s for a marker outside, 2|s| inside), counted only when L_c < alpha (Eq. 2's gate).
// The seed measures s to the nearest vertex with that vertex's normal; hoikit measures
// it to the nearest surface point with the pseudo-normal of its face, edge or vertex,
// so the loss does not depend on how finely the mesh is tessellated.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hoikit/geometry/mesh_surface.h"
#include "hoikit/geometry/rigid3.h"

namespace hoikit {

struct MarkerFit {
  Eigen::Vector3d in_object = Eigen::Vector3d::Zero();  // metres
  double signed_distance = 0.0;  // metres, to the surface less the marker radius
  bool used = false;             // |signed_distance| < alpha
};

inline double MarkerLoss(double signed_distance) {
  return signed_distance >= 0.0 ? signed_distance : -2.0 * signed_distance;
}

// The least-squares residual the Ceres solver uses for a marker: s outside,
// inside_weight * s inside (inside_weight 2 makes residual^2 = loss^2 of Eq. 1).
inline double MarkerResidualValue(double signed_distance, double inside_weight) {
  return signed_distance >= 0.0 ? signed_distance : inside_weight * signed_distance;
}

// Every marker's fit at `object_from_body` (markers as columns, body frame, metres).
std::vector<MarkerFit> FitMarkers(const MeshSurface& surface,
                                  const Eigen::Matrix3Xd& markers_in_body,
                                  const Rigid3d& object_from_body, double alpha,
                                  double marker_radius);

// Eq. 2's sum of MarkerLoss over the used markers (metres).
double RegistrationObjective(const std::vector<MarkerFit>& fits);
int CountUsed(const std::vector<MarkerFit>& fits);

}  // namespace hoikit
