// Fingertip forces of the gripper holding the object at rest (seed 004 §4.3: one FSR
// per finger measuring the contact force).
//
// Model. Each finger i touches the object at p_i (object frame) and pushes along the
// inward normal n_i with a 3D contact force f_i (normal part plus friction). At rest
// the forces balance gravity m g acting at the centre of mass c:
//     sum_i f_i + m g = 0,        sum_i (p_i - c) x f_i = 0,
// six equations G f = w in the 3n unknowns f. The forces are the sum of
//   (a) the minimum-norm solution G^+ w: the load share that carries the weight, and
//   (b) the thumb spring's squeeze: a nominal pinch (thumb pushes with `squeeze_n`,
//       the fingers each with an equal share) projected onto the null space of G, so
//       it is an internal force that changes no equation above.
// Each sensor reads the normal component f_i . n_i plus Gaussian noise, clamped to
// its range [0, range_n]. Friction is not bounded here (no friction cone check); the
// summary reports the smallest normal force so a caller can see a grasp that would
// need the finger to pull.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hoikit/sim/mass_model.h"
#include "hoikit/core/random.h"

namespace hoikit {

struct Contact {
  std::string finger;
  Eigen::Vector3d point_in_object = Eigen::Vector3d::Zero();    // metres
  Eigen::Vector3d normal_in_object = Eigen::Vector3d::UnitZ();  // unit, into the object
};

struct GraspForceOptions {
  double squeeze_n = 4.0;    // thumb spring preload, newtons
  double noise_n = 0.02;     // sensor noise standard deviation, newtons
  double range_n = 10.0;     // FSR range (Alpha MF01A-N-221-A01: 10 N)
  double gravity = 9.80665;  // m/s^2

  void Check() const;
};

struct GraspForces {
  std::vector<Eigen::Vector3d> force_in_object;  // per contact, on the object, newtons
  std::vector<double> normal_n;                  // true normal components
  std::vector<double> reading_n;                 // what the sensors report
};

// `gravity_dir_in_object`: unit direction of gravity in the object frame at this step.
GraspForces SolveGraspForces(const std::vector<Contact>& contacts,
                             const MassProperties& mass,
                             const Eigen::Vector3d& gravity_dir_in_object,
                             const GraspForceOptions& options, Rng* rng);

}  // namespace hoikit
