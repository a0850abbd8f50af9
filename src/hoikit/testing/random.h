// Seeded random rotations, directions, numbers and point sets for tests. The same
// generator state gives the same values.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>

namespace hoikit::testing {

// A rotation uniformly distributed over SO(3) (normalised 4-D Gaussian quaternion).
inline Eigen::Matrix3d RandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng))
      .normalized()
      .toRotationMatrix();
}

// A direction uniformly distributed over the unit sphere.
inline Eigen::Vector3d RandomUnitVector(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

// A number uniform in [lo, hi).
inline double Uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// `n` points uniform in the cube [-scale, scale]^3 (metres), one per column.
inline Eigen::Matrix3Xd RandomPoints(std::mt19937& rng, int n, double scale = 0.1) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::Matrix3Xd p(3, n);
  for (int i = 0; i < n; ++i) p.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return p;
}

}  // namespace hoikit::testing
