// The mass and centre of mass from the fingertips' normal-force readings alone, over
// the rotation sequence (seed 004 §2.1, §4.3), with their covariance and what the
// sequence and a normal-only sensor can determine.
//
// Frame. The fixed fingers touch one face of the object; over the steps their contact
// points define the finger frame: origin o (their mean), `along` the line they spread
// along (the principal axis of their scatter in their plane), `height` out of the
// face (against the fingers' inward normal n), `across` = height x along. The CoM is
// estimated in these axes (c = c_along along + c_across across + c_height height,
// object frame, origin at the object's); for the simulated gripper they are the
// object's x, y and z.
//
// Contact model (what the estimate assumes). Point contacts; the fingers' friction lies
// in their plane; each sensor reads the normal force N_i along its contact's normal
// n_i. The opposing contact (the spring-loaded thumb, 2h below the fingers' plane)
// carries, along the finger line and across it separately (ThumbShear):
//   kNone         no friction;
//   kProportional an unknown fixed share b of the weight's component in that
//                 direction d (t = -b (g . d) d), estimated;
//   kFree         any friction.
// Friction in the fingers' plane has no moment about axes in the plane and no force
// along n, so these hold without it, per step:
//   n . (sum_i N_i n_i + m g) = 0                                     always
//   along  . (sum_i (p_i - o) x N_i n_i + (c - o) x m g + M_thumb) = 0   unless across
//   free across . (same) = 0                                               unless along
//   free
// (M_thumb: the moment of the thumb's modelled friction), linear in
// theta = (m, m c_along, m c_across, m c_height, shares). Each step's equations are
// whitened by their noise (readings sigma_N; contact points sigma_p and normals
// sigma_n move the moments by N sigma_p and N |p - o| sigma_n) and solved together by
// least squares through the SVD of the column-scaled design. A combination is
// determined when it lies in the design's row space (singular values above
// rank_tolerance times the largest); a component is reported only when it is
// determined and its 1-sigma within the limit, otherwise the reason is given instead
// of a number. A reduced chi^2 above 1 scales the covariance. The design's columns are
// scaled to physical units (kg; kg times the grasp's RMS size for m c), so its
// condition number measures how well the rotations excite the parameters.
//
// What that determines (docs/physics.md has the measurements). Rotating about an axis
// in the fingers' plane moves g through n and one in-plane direction: the normal
// equation gives m; the moment about `across` gives c_along (with g . n) and c_height
// (with the in-plane g); the moment about `along` gives c_across. A thumb share b
// along the line moves the apparent c_height by 2 h b exactly (so kProportional, the
// default, leaves c_height undetermined), and with the fingers in a line the moment
// about it is held mostly by the shear couple between thumb and fingers, not by
// normal forces: kFree across, the default, leaves c_across undetermined. The
// defaults thus give m and c_along; kFree both ways leaves only m.
// One orientation leaves the CoM's component along gravity undetermined; a few
// degrees of rotation determine it only poorly (its 1-sigma exceeds the limit).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/physics/grasp_statics.h"

namespace hoikit {

enum class ThumbShear { kNone, kProportional, kFree };

// "none", "proportional", "free", and back (nullopt for another name).
const char* ThumbShearName(ThumbShear shear);
std::optional<ThumbShear> ThumbShearFromName(const std::string& name);

struct ComFromForcesOptions {
  std::string opposing_contact = "thumb";  // the contact opposite the fingers' face
  // Its friction along the finger line and across it (above).
  ThumbShear thumb_shear_along = ThumbShear::kProportional;
  ThumbShear thumb_shear_across = ThumbShear::kFree;
  double reading_sigma_n = 0.02;     // 1-sigma sensor noise, newtons
  double contact_sigma_m = 0.0005;   // 1-sigma of a tracked contact point, metres
  double normal_sigma_rad = 0.005;   // 1-sigma tilt of a tracked contact normal
  double max_com_sigma_m = 0.001;    // a CoM component with a larger 1-sigma: not given
  double max_mass_sigma_rel = 0.05;  // the mass's 1-sigma relative to it, likewise
  double rank_tolerance = 1e-9;      // of the design's singular values, relative
  bool inflate_by_residual = true;   // scale the covariance by chi^2/dof when > 1

  void Check() const;
};

struct EstimatedComponent {
  // "mass_kg", "com_along_m", "com_across_m", "com_height_m".
  std::string name;
  bool identifiable = false;
  double value = 0.0;  // kg or metres; only when identifiable
  double sigma = 0.0;  // 1-sigma, when determined (also when too large)
  std::string reason;  // why not identifiable
};

struct ComFromForces {
  std::vector<EstimatedComponent> components;  // m, c_along, c_across, c_height
  // Of the components in kg and metres; rows and columns of components that are not
  // identifiable are zero.
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
  // The finger frame in the object frame: columns along, across, height; its origin.
  Eigen::Matrix3d finger_axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d finger_origin = Eigen::Vector3d::Zero();
  std::string contact_model;            // the assumption, in words
  std::vector<std::string> parameters;  // the estimated theta's names
  int steps = 0, equations = 0, rank = 0;
  // Largest over smallest singular value of the whitened design in physical units
  // (above); 0 when it is rank-deficient (see undetermined).
  double condition_number = 0.0;
  double determined_condition_number = 0.0;  // over the determined directions only
  std::vector<std::string> undetermined;     // combinations the data cannot fix
  double chi2_per_dof = 0.0;                 // 0 without spare equations
  double covariance_scale = 1.0;             // applied inflation
  double rotation_span_rad = 0.0;            // largest angle between two steps' gravity

  bool AnyIdentifiable() const;
  // The CoM in the object frame and its covariance, when all three components are
  // identifiable.
  std::optional<Eigen::Vector3d> ComInObject() const;
  Eigen::Matrix3d ComCovarianceInObject() const;
  // The truth's components in the finger axes, to compare with the estimate.
  Eigen::Vector3d InFingerAxes(const Eigen::Vector3d& com_in_object) const {
    return finger_axes.transpose() * com_in_object;
  }
};

// Error(kBadInput) for a step without the opposing contact or with fewer than two
// fingers besides it.
ComFromForces EstimateComFromForces(const std::vector<GraspStep>& steps,
                                    const ComFromForcesOptions& options = {});

}  // namespace hoikit
