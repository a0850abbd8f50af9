// Test helpers for the geometry tests: seeded random rotations and points, and matrix
// distances. Header-only, used by *_test.cc only.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

namespace hoikit::testing {

// A rotation uniformly distributed over SO(3) (normalised 4-D Gaussian quaternion).
inline Eigen::Matrix3d RandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng))
      .normalized()
      .toRotationMatrix();
}

inline Eigen::Vector3d RandomUnitVector(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

inline double Uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Largest absolute difference of two matrices' entries.
template <typename A, typename B>
double MaxAbsDiff(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// An angle wrapped to (-pi, pi].
inline double WrapAngle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

}  // namespace hoikit::testing
