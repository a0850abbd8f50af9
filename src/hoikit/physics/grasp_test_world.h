// Test data for the grasp statics: the gripper of seed 004 §4.3 reduced to its
// statics, with forces from a solver of its own (not the estimator's equations).
#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "hoikit/physics/grasp_statics.h"
#include "hoikit/physics/mass_properties.h"

namespace hoikit::testing {

struct GraspWorld {
  MassProperties body{0.132, Eigen::Vector3d(-0.0016, -0.0008, 0.0011),
                      Eigen::Vector3d(4.8e-5, 1.19e-4, 1.19e-4).asDiagonal()};
  double squeeze_n = 4.0;
  double thumb_shear_share = 0.0;  // share of the in-plane weight the thumb carries
  double noise_n = 0.0;
  // The fingers in one line along x, as on the simulated gripper: they cannot hold a
  // moment about that line, so the thumb's shear across it (y) does, solved with the
  // fingers' forces. Otherwise they are spread in y and the thumb has no y shear.
  bool fingers_in_line = false;
  // Steps: rotations about the object's y axis (the pronation axis of the box world).
  std::vector<double> angles_rad;
};

// Thumb near (0, 0, -0.025) pushing +z; index, middle, pinky on +z along x. The thumb's
// force is its squeeze along +z (plus `thumb_shear_share` of the in-plane weight,
// opposed); the fingers' 9 force components are the minimum-norm solution of the six
// equilibrium equations. Readings = normal components (+ noise).
inline std::vector<GraspStep> MakeGraspSteps(const GraspWorld& w, std::mt19937* rng) {
  const double y[3] = {w.fingers_in_line ? 0.001 : 0.006,
                       w.fingers_in_line ? 0.001 : -0.006,
                       w.fingers_in_line ? 0.001 : 0.006};
  const Eigen::Vector3d points[4] = {{0.0003, -0.0002, -0.025},
                                     {0.034, y[0], 0.025},
                                     {0.0, y[1], 0.025},
                                     {-0.034, y[2], 0.025}};
  const char* names[4] = {"thumb", "index", "middle", "pinky"};
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<GraspStep> steps;
  for (std::size_t k = 0; k < w.angles_rad.size(); ++k) {
    const double a = w.angles_rad[k];
    GraspStep s;
    s.step = static_cast<int>(k);
    // Gravity (box -z) seen from the object rotated by a about y.
    s.gravity_in_object = 9.80665 * Eigen::Vector3d(std::sin(a), 0.0, -std::cos(a));
    const Eigen::Vector3d weight = w.body.mass_kg * s.gravity_in_object;
    Eigen::Vector3d thumb(0, 0, w.squeeze_n);
    thumb.head<2>() -= w.thumb_shear_share * weight.head<2>();
    // Fingers (and the thumb's y shear when in line):
    // [I I I (e_y); [p1-c]x ... ([p0-c]x e_y)] f = -(weight + thumb, (p0 - c) x thumb).
    Eigen::Matrix<double, 6, 10> g = Eigen::Matrix<double, 6, 10>::Zero();
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d r = points[i + 1] - w.body.com_in_object;
      Eigen::Matrix3d skew;
      skew << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
      g.block<3, 3>(0, 3 * i).setIdentity();
      g.block<3, 3>(3, 3 * i) = skew;
    }
    if (w.fingers_in_line) {
      g(1, 9) = 1;
      g.block<3, 1>(3, 9) =
          (points[0] - w.body.com_in_object).cross(Eigen::Vector3d::UnitY());
    }
    Eigen::Matrix<double, 6, 1> rhs;
    rhs << -(weight + thumb), -(points[0] - w.body.com_in_object).cross(thumb);
    const Eigen::VectorXd f = g.completeOrthogonalDecomposition().solve(rhs);
    thumb.y() += f(9);
    for (int i = 0; i < 4; ++i) {
      ContactReading c;
      c.finger = names[i];
      c.point_in_object = points[i];
      c.normal_in_object = Eigen::Vector3d(0, 0, i == 0 ? 1 : -1);
      const Eigen::Vector3d force =
          i == 0 ? thumb : Eigen::Vector3d(f.segment<3>(3 * (i - 1)));
      c.normal_n = force.dot(c.normal_in_object) + w.noise_n * noise(*rng);
      s.contacts.push_back(c);
    }
    steps.push_back(s);
  }
  return steps;
}

// n angles evenly over `span_rad` starting at `start_rad`.
inline std::vector<double> Angles(int n, double span_rad, double start_rad = 0.0) {
  std::vector<double> a;
  for (int k = 0; k < n; ++k) a.push_back(start_rad + span_rad * k / n);
  return a;
}

}  // namespace hoikit::testing
