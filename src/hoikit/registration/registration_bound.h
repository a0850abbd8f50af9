// The Cramer-Rao bound of object registration (seed 003 C.1): the smallest covariance
// any unbiased estimate of object_from_body can have from markers on the surface with
// Gaussian noise of `noise` metres per axis. Only a marker's displacement along the
// surface normal changes its residual (the signed distance), so each marker gives the
// Fisher information J^T J / noise^2 with J = [x × n, n] (x the marker in the object
// frame, n the surface normal there; rotation about the object origin, then
// translation). The bound is the inverse of the summed information.
//
// It is what the accuracy target has to be compared with: on the simulated world's
// shapes (sim/surface_markers_world.h) with 14 markers at 0.5 mm the rotation bound is
// 1-3 degrees (RMS angle), as the objective is flat-ish about the long axis of a
// rounded object; 0.3 degrees needs ~10x less noise or ~10x larger lever arms.
#pragma once

#include <Eigen/Core>

#include "hoikit/geometry/mesh_surface.h"

namespace hoikit {

struct RegistrationBound {
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  double rotation_rms = 0.0;     // radians: sqrt(trace) of the rotation block (RMS angle)
  double translation_rms = 0.0;  // metres: likewise for the object origin's position
  bool determined = false;       // false when the information matrix is singular
};

// markers_in_object: the noiseless marker centres (3 x K, metres, object frame); their
// normals are those of the nearest surface point. Throws hoikit::Error (usage) when
// noise is not > 0.
RegistrationBound ComputeRegistrationBound(const MeshSurface& surface,
                                           const Eigen::Matrix3Xd& markers_in_object,
                                           double noise);

}  // namespace hoikit
