// The templated rotations agree with the double ones and differentiate correctly
// through ceres::Jet.
#include "hoikit/geometry/rotation_autodiff.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <random>

#include "hoikit/geometry/rotation.h"
#include "hoikit/testing/matchers.h"
#include "hoikit/testing/random.h"

namespace hoikit {
namespace {

using testing::MaxAbsDiff;
using testing::RandomUnitVector;
using testing::Uniform;
using Jet3 = ceres::Jet<double, 3>;

// Seeds a 3-vector of jets with the identity as derivative.
Eigen::Matrix<Jet3, 3, 1> Variables(const Eigen::Vector3d& x) {
  Eigen::Matrix<Jet3, 3, 1> v;
  for (int i = 0; i < 3; ++i) {
    v(i) = Jet3(x(i), i);
  }
  return v;
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& x) {
  Eigen::Matrix3d k;
  k << 0, -x.z(), x.y(), x.z(), 0, -x.x(), -x.y(), x.x(), 0;
  return k;
}

TEST(RotationAutodiff, DoubleFormsAgreeWithRotationH) {
  std::mt19937 rng(31);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d aa = RandomUnitVector(rng) * Uniform(rng, 0.0, 3.1);
    const Eigen::Vector3d p = RandomUnitVector(rng);
    const Eigen::Matrix3d r = RotationFromAngleAxis(aa);
    EXPECT_LT(MaxAbsDiff(RotationFromAngleAxis<double>(aa), r), 4e-15);
    EXPECT_LT(MaxAbsDiff(AngleAxisRotatePoint<double>(aa, p), r * p), 4e-15);
    const double yaw = Uniform(rng, -3, 3), pitch = Uniform(rng, -1.5, 1.5),
                 roll = Uniform(rng, -3, 3);
    EXPECT_LT(MaxAbsDiff(RotationFromEulerZYX(yaw, pitch, roll),
                         RotationFromEuler(EulerIntrinsicZYX{yaw, pitch, roll})),
              4e-15);
  }
}

// d(R(w) p)/dw at w = 0 is -[p]x, the classic small-rotation Jacobian.
TEST(RotationAutodiff, JacobianAtIdentity) {
  std::mt19937 rng(32);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d p = RandomUnitVector(rng) * Uniform(rng, 0.1, 10);
    const Eigen::Matrix<Jet3, 3, 1> rotated =
        AngleAxisRotatePoint(Variables(Eigen::Vector3d::Zero()), p.cast<Jet3>().eval());
    Eigen::Matrix3d jacobian;
    for (int r = 0; r < 3; ++r) {
      jacobian.row(r) = rotated(r).v.transpose();
    }
    EXPECT_LT(MaxAbsDiff(jacobian, -Skew(p)), 1e-15);
  }
}

// Jet derivatives of the matrix against central differences, away from the identity.
TEST(RotationAutodiff, JacobianMatchesNumericDifferentiation) {
  std::mt19937 rng(33);
  constexpr double kStep = 1e-6;  // central difference error ~ kStep^2 = 1e-12
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d aa = RandomUnitVector(rng) * Uniform(rng, 0.01, 3.0);
    const Eigen::Matrix<Jet3, 3, 3> r = RotationFromAngleAxis(Variables(aa));
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d step = Eigen::Vector3d::Unit(k) * kStep;
      const Eigen::Matrix3d numeric =
          (RotationFromAngleAxis(Eigen::Vector3d(aa + step)) -
           RotationFromAngleAxis(Eigen::Vector3d(aa - step))) /
          (2 * kStep);
      Eigen::Matrix3d analytic;
      for (int e = 0; e < 9; ++e) {
        analytic(e) = r(e).v(k);
      }
      EXPECT_LT(MaxAbsDiff(analytic, numeric), 1e-8);
    }
    const Eigen::Matrix<Jet3, 3, 1> angles = Variables(aa);
    const Eigen::Matrix<Jet3, 3, 3> euler =
        RotationFromEulerZYX(angles(0), angles(1), angles(2));
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d plus = aa, minus = aa;
      plus(k) += kStep;
      minus(k) -= kStep;
      const Eigen::Matrix3d numeric =
          (RotationFromEulerZYX(plus(0), plus(1), plus(2)) -
           RotationFromEulerZYX(minus(0), minus(1), minus(2))) /
          (2 * kStep);
      Eigen::Matrix3d analytic;
      for (int e = 0; e < 9; ++e) {
        analytic(e) = euler(e).v(k);
      }
      EXPECT_LT(MaxAbsDiff(analytic, numeric), 1e-8);
    }
  }
}

}  // namespace
}  // namespace hoikit
