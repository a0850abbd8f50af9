// Fingertip forces of the gripper holding the object at rest (seed 004 §4.3: one FSR
// per finger measuring the contact force).
//
// Each finger i touches the object at p_i (object frame) and pushes along the inward
// normal n_i with a 3D contact force f_i (normal part plus friction). At rest the
// forces balance gravity m g acting at the centre of mass c:
//     sum_i f_i + m g = 0,        sum_i (p_i - c) x f_i = 0,
// six equations G f = w in the 3n unknowns f: the grasp is statically indeterminate,
// and how the load is shared is what the contact model decides.
//
// kSprings (default): compliant contacts. Each fingertip is a linear spring with
// stiffness K_i = k_n n_i n_i^T + k_t (I - n_i n_i^T) (the silicone pad and the finger
// link for the fixed fingers; the thumb is held only by its spring). The thumb's spring
// is preloaded with `squeeze_n` along n_0. Under the load the object moves by a small
// twist xi = (dt, dtheta) (about c), each contact point by u_i = dt + dtheta x (p_i - c),
// and
//     f_i = s_i - K_i u_i,   s_0 = squeeze_n n_0, s_i = 0 for the fingers,
//     xi = K^-1 (w_g + w_s),  K = sum_i J_i^T K_i J_i,  J_i = [I, -[p_i - c]x],
// with w_g = (m g, 0) and w_s the preload's wrench about c. The displacement (well
// under 0.1 mm for the defaults) is not applied to the poses.
// kMinimumNorm (the earlier model, kept as an option): the minimum-norm solution
// G^+ w (the load share that carries the weight) plus the thumb's squeeze (thumb pushes
// with `squeeze_n`, the fingers each an equal share) projected onto the null space of
// G, an internal force that changes no equation above. It lets every contact, the
// thumb too, carry a quarter or so of the friction.
//
// Each sensor reads the normal component f_i . n_i plus Gaussian noise, clamped to its
// range [0, range_n]. Friction is not bounded here (no friction cone check); the
// summary reports the smallest normal force so a caller can see a grasp that would
// need a finger to pull.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/core/random.h"
#include "hoikit/sim/mass_model.h"

namespace hoikit {

struct Contact {
  std::string finger;
  Eigen::Vector3d point_in_object = Eigen::Vector3d::Zero();    // metres
  Eigen::Vector3d normal_in_object = Eigen::Vector3d::UnitZ();  // unit, into the object
};

enum class ContactModel {
  kSprings,      // compliant fingertips (above)
  kMinimumNorm,  // minimum-norm load share plus the projected squeeze
};

struct GraspForceOptions {
  ContactModel model = ContactModel::kSprings;
  double squeeze_n = 4.0;    // thumb spring preload, newtons
  double noise_n = 0.02;     // sensor noise standard deviation, newtons
  double range_n = 10.0;     // FSR range (Alpha MF01A-N-221-A01: 10 N)
  double gravity = 9.80665;  // m/s^2
  // kSprings: stiffness along the normal and across it, N/m. The fixed fingers: the
  // silicone pad (2 mm, seed 004 §4.3) in series with the printed finger link; the
  // thumb: its spring, whose tip gives way about as easily sideways as along its
  // travel. Contact 0 is the thumb.
  double finger_normal_stiffness = 2.0e4;
  double finger_tangential_stiffness = 1.0e4;
  double thumb_normal_stiffness = 500.0;
  double thumb_tangential_stiffness = 500.0;

  void Check() const;
};

struct GraspForces {
  std::vector<Eigen::Vector3d> force_in_object;  // per contact, on the object, newtons
  std::vector<double> normal_n;                  // true normal components
  std::vector<double> reading_n;                 // what the sensors report
};

// `gravity_dir_in_object`: unit direction of gravity in the object frame at this step.
// Contact 0 is the thumb.
GraspForces SolveGraspForces(const std::vector<Contact>& contacts,
                             const MassProperties& mass,
                             const Eigen::Vector3d& gravity_dir_in_object,
                             const GraspForceOptions& options, Rng* rng);

// "springs" or "min-norm", and back (nullopt for another name).
const char* ContactModelName(ContactModel model);
std::optional<ContactModel> ContactModelFromName(const std::string& name);

}  // namespace hoikit
