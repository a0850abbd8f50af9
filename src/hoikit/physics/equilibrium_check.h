// Force-pose consistency at rest (seed 004 §4.3): given the object's true mass
// properties, do a step's normal-force readings, contact points and gravity direction
// balance? Each contact pushes with its reading along its normal and may add any
// friction in its tangent plane (point contacts with Coulomb friction); the friction
// is chosen to balance as much of the wrench as it can, spread over the contacts in
// proportion to their normal forces (the least-squares friction ratios s_i = t_i / N_i,
// torques weighed by 1 / length_scale_m, directions that friction reaches only weakly
// left out). What friction cannot balance -- with the
// fingers on two opposite faces, the net force along the normals -- is the residual:
// a reading off by more than the noise allows, or wrong mass properties. The friction
// ratio |t_i| / N_i is the friction coefficient contact i needs; above the pads' it
// would have slipped.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hoikit/physics/grasp_statics.h"
#include "hoikit/physics/mass_properties.h"

namespace hoikit {

struct EquilibriumOptions {
  double reading_sigma_n = 0.02;    // 1-sigma noise of a reading, newtons
  double max_residual_sigma = 4.0;  // a larger residual (in sigma) flags a misread
  // Static friction coefficient of the silicone pads on the printed object: a step
  // that needs more at any contact slipped. Silicone rubber on smooth plastics grips
  // at 0.5-1 and more; 0.8 is a cautious middle.
  double friction_coefficient = 0.8;
  double length_scale_m = 0.05;  // torques / this length weigh as forces
  // Friction directions weaker than this share of the strongest are not used (a
  // truncated SVD): with two parallel faces the normals' direction is out of reach,
  // and the tracked normals' slight tilt must not bring it within (at 0.3 degrees it
  // would take 200 times the normal force).
  double friction_rank_tolerance = 0.05;

  void Check() const;
};

struct StepEquilibrium {
  int step = 0;
  Eigen::Vector3d residual_force_n = Eigen::Vector3d::Zero();    // object frame
  Eigen::Vector3d residual_torque_nm = Eigen::Vector3d::Zero();  // about the CoM
  double residual_sigma = 0.0;  // Mahalanobis size of the residual under reading noise
  std::vector<double> friction_needed;  // |t_i| / N_i per contact (0 for a lost one)
  double max_friction_needed = 0.0;
  bool lost_contact = false;  // a reading <= 0: the contact cannot push
  bool misread = false;       // residual_sigma > max_residual_sigma
  bool slipped = false;       // max_friction_needed > friction_coefficient

  bool Consistent() const { return !lost_contact && !misread && !slipped; }
};

struct EquilibriumCheck {
  std::vector<StepEquilibrium> steps;
  int inconsistent = 0;  // steps with a flag
  double max_residual_sigma = 0.0;
  double max_friction_needed = 0.0;
};

// `body`: mass properties in the object frame. Error(kBadInput) for a step with fewer
// than two contacts.
EquilibriumCheck CheckEquilibrium(const std::vector<GraspStep>& steps,
                                  const MassProperties& body,
                                  const EquilibriumOptions& options = {});

}  // namespace hoikit
