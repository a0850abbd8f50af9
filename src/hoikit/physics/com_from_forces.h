// The mass and centre of mass from the fingertips' normal-force readings alone, over
// the rotation sequence (seed 004 §2.1, §4.3), with their covariance and what the
// sequence and a normal-only sensor can determine.
//
// Contact model (what the estimate assumes). Point contacts; the fixed fingers touch
// one face, their contact points lie in one plane (fitted per step: point o, normal n
// = the fingers' mean inward normal, tangents u, v) and their friction lies in it; each
// sensor reads the normal force N_i along its contact's normal n_i. The opposing
// contact (the spring-loaded thumb) carries, by `thumb_shear`:
//   kNone         its normal force only (a thumb held by a soft spring slides aside);
//   kProportional besides, a fixed unknown share of the in-plane weight,
//                 t = -(b_u (g.u) u + b_v (g.v) v), b_u and b_v estimated;
//   kFree         any friction at all (the general case).
// Friction in the fingers' plane has no moment about the plane's u and v axes, and
// none along n, so three equations per step hold without it:
//   n . (sum_i N_i n_i + m g) = 0
//   u . (sum_i (p_i - o) x N_i n_i + (c - o) x m g + thumb shear moment) = 0, same for v,
// linear in theta = (m, m c, b_u, b_v). Each step's equations are whitened by their
// noise (readings sigma_N; contact points sigma_p in the plane and normals sigma_n,
// which move the moments by N sigma_p and N |p - o| sigma_n) and solved together by
// least squares through the SVD of the column-scaled design. A combination of the
// parameters is determined when it lies in the design's row space (singular values
// above rank_tolerance times the largest); a component is reported only when it is
// determined and its 1-sigma is within the limit, otherwise the reason is given
// instead of a number. When the residual exceeds the noise (reduced chi^2 > 1) the
// covariance is scaled by it.
//
// What that gives (measured, docs/physics.md): rotating about an axis in the fingers'
// plane moves g through n and one tangent, which determines m (normal equation),
// both in-plane CoM components (moments with g.n) and the CoM's height above the plane
// (moments with the in-plane g) -- under kNone. Under kProportional the height trades
// off exactly against the thumb's share of the shear (a thumb share a moves the
// apparent height by 2 h a, h the thumb's depth below the plane), and under kFree only
// m is determined. One orientation leaves the CoM's component along gravity
// undetermined; a few degrees of rotation determine it only poorly.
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
  ThumbShear thumb_shear = ThumbShear::kNone;
  double reading_sigma_n = 0.02;     // 1-sigma sensor noise, newtons
  double contact_sigma_m = 0.0005;   // 1-sigma of a tracked contact point, metres
  double normal_sigma_rad = 0.005;   // 1-sigma tilt of a tracked contact normal
  double max_com_sigma_m = 0.001;    // a CoM component with a larger 1-sigma: not given
  double max_mass_sigma_rel = 0.05;  // the mass's 1-sigma relative to it, likewise
  double rank_tolerance = 1e-9;      // of the scaled design's singular values
  bool inflate_by_residual = true;   // scale the covariance by chi^2/dof when > 1

  void Check() const;
};

struct EstimatedComponent {
  std::string name;  // "mass_kg", "com_x_m", "com_y_m", "com_z_m" (object frame)
  bool identifiable = false;
  double value = 0.0;  // kg or metres; only when identifiable
  double sigma = 0.0;  // 1-sigma, when determined (also when too large)
  std::string reason;  // why not identifiable
};

struct ComFromForces {
  std::vector<EstimatedComponent> components;  // m, c_x, c_y, c_z
  // Of (m, c_x, c_y, c_z) in kg and metres; rows and columns of components that are
  // not determined are zero.
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
  std::string contact_model;            // the assumption, in words
  std::vector<std::string> parameters;  // the estimated theta's names
  int steps = 0, equations = 0, rank = 0;
  // Largest over smallest singular value of the column-scaled, whitened design; 0
  // when it is rank-deficient (see undetermined).
  double condition_number = 0.0;
  double determined_condition_number = 0.0;  // over the determined directions only
  std::vector<std::string> undetermined;     // combinations the data cannot fix
  double chi2_per_dof = 0.0;                 // 0 without spare equations
  double covariance_scale = 1.0;             // applied inflation
  double rotation_span_rad = 0.0;            // largest angle between two steps' gravity

  bool AnyIdentifiable() const;
};

// Error(kBadInput) for a step without the opposing contact or with fewer than two
// fingers besides it.
ComFromForces EstimateComFromForces(const std::vector<GraspStep>& steps,
                                    const ComFromForcesOptions& options = {});

}  // namespace hoikit
