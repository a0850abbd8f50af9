// Object registration (seed 003 C.1): the pose object_from_body of an object mesh
// relative to the rigid body B formed by the markers stuck on its surface, from a
// manual initial pose, minimising Eq. 2 over the markers within alpha of the surface
// (marker_loss.h).
//
// Two solvers of the same objective:
// - RegisterObject (the default, Ceres): Levenberg-Marquardt on the squared per-marker
//   losses, residual s (outside) or 2s (inside), so that residual^2 = loss^2. The
//   nearest surface point and its direction are recomputed at every evaluation (the
//   residual's derivative is the exact gradient of the signed distance wherever the
//   nearest point is unique), and the markers within alpha are reselected between
//   rounds until the selection stops changing. Converges in a few iterations.
// - RegisterObjectAdam (the seed's solver): Adam on the literal sum of losses, with
//   the gate applied at every step, learning rate 1e-4 per step on the rotation
//   (radians) and the translation (metres). Needs thousands of steps; kept to compare.
// bench/registration_bench.cc measures both (error, time, convergence basin): on a
// 10 x 6 x 4 cm irregular blob with 14 markers at 0.5 mm noise, started 5 degrees and
// 5 mm off, Ceres reaches 2.0 deg / 0.63 mm mean error in 3.6 ms of CPU per
// registration, Adam (6,000 steps) 2.1 deg / 0.73 mm in 260 ms; Ceres keeps 85 % of
// the trials within 3 deg / 2 mm up to 30 degrees off, 75 % at 45, 25 % at 90.
//
// The pose's 1 sigma comes from the Gauss-Newton normal matrix of the used markers'
// signed distances in the object frame (rotation about the object origin, then
// translation), scaled by the residuals' variance; a pose the markers do not fix (too
// few markers, or markers on a surface that slides or turns into itself, such as a
// sphere or a cylinder's side) has a near-singular normal matrix and is reported as
// not determined, with the weak direction.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hoikit/geometry/mesh_surface.h"
#include "hoikit/geometry/rigid3.h"
#include "hoikit/registration/marker_loss.h"

namespace hoikit {

struct ObjectRegistrationOptions {
  double alpha = 0.01;          // metres: Eq. 2's gate on a marker's contact distance
  double marker_radius = 0.0;   // metres: marker centres sit this far outside the surface
  // Residual factor of a marker inside the surface (Ceres): 2 is Eq. 1 (contact plus
  // penetration), 1 plain least squares of the signed distances.
  double inside_weight = 2.0;
  int min_markers = 3;          // markers within alpha needed at the initial pose
  int max_rounds = 10;          // reselections of the markers within alpha (Ceres)
  int max_iterations = 50;      // Levenberg-Marquardt iterations per round (Ceres)
  int adam_steps = 6000;        // Adam steps
  double adam_learning_rate = 1e-4;  // per step, radians and metres (the seed's 1e-4)
  // Smallest eigenvalue of the normal matrix (rotation scaled by the markers' RMS
  // distance from their centroid) relative to the largest, below which the pose is
  // not determined.
  double min_condition = 1e-6;
  void Check() const;  // throws hoikit::Error (usage) naming the option
};

struct ObjectRegistration {
  Rigid3d object_from_body;
  std::vector<MarkerFit> markers;  // at the solution
  double objective = 0.0;          // Eq. 2 at the solution, metres
  int used_markers = 0;
  int rounds = 0;                  // selection rounds (Ceres) or 1 (Adam)
  int iterations = 0;              // solver iterations / steps in all
  bool determined = false;         // see above; the 1 sigma is valid only when true
  std::string undetermined_reason;  // when !determined
  double rotation_sigma = 0.0;     // radians, largest 1 sigma over the rotation axes
  double translation_sigma = 0.0;  // metres, largest 1 sigma over directions
};

// Throws hoikit::Error (bad input) when the mesh is not closed (the penetration term
// needs an inside) or fewer than min_markers markers are within alpha of the surface
// at the initial pose (the message gives the count and the nearest distances).
ObjectRegistration RegisterObject(const MeshSurface& surface,
                                  const Eigen::Matrix3Xd& markers_in_body,
                                  const Rigid3d& object_from_body_init,
                                  const ObjectRegistrationOptions& options = {});

ObjectRegistration RegisterObjectAdam(const MeshSurface& surface,
                                      const Eigen::Matrix3Xd& markers_in_body,
                                      const Rigid3d& object_from_body_init,
                                      const ObjectRegistrationOptions& options = {});

// Fills determined, undetermined_reason and the sigmas of `result` from its markers.
void AssessRegistration(const MeshSurface& surface, const ObjectRegistrationOptions& options,
                        ObjectRegistration* result);

// Shared checks of both solvers (the throws described above).
void CheckRegistrationInputs(const MeshSurface& surface,
                             const Eigen::Matrix3Xd& markers_in_body,
                             const Rigid3d& object_from_body_init,
                             const ObjectRegistrationOptions& options);

}  // namespace hoikit
