// gmock matchers and comparisons for tests: Eigen matrices and vectors within a
// distance, rigid transforms within a rotation and a translation tolerance.
//
//   EXPECT_THAT(point_in_rig, testing::EigenNear(truth, 1e-9));
//   EXPECT_THAT(ref_from_body, testing::IsNearRigid(truth, 1e-8, 1e-9));
#pragma once

#include <gmock/gmock.h>

#include <cmath>
#include <numbers>
#include <ostream>

#include "hoikit/geometry/rigid3.h"

namespace hoikit {

// gtest prints a Rigid3d through this (found by argument-dependent lookup).
inline void PrintTo(const Rigid3d& pose, std::ostream* out) {
  *out << "Rigid3d(q = [" << pose.rotation.w() << ", " << pose.rotation.x() << ", "
       << pose.rotation.y() << ", " << pose.rotation.z() << "], t = ["
       << pose.translation.x() << ", " << pose.translation.y() << ", "
       << pose.translation.z() << "] m)";
}

namespace testing {

// An Eigen matrix or vector whose distance to `expected`, the norm of the difference
// (Euclidean for vectors, Frobenius for matrices), is below `max_distance`.
MATCHER_P2(EigenNear, expected, max_distance,
           std::string(negation ? "is not" : "is") + " closer than " +
               ::testing::PrintToString(max_distance) + " to\n" +
               ::testing::PrintToString(expected)) {
  const double distance = (arg - expected).norm();
  *result_listener << "at distance " << distance;
  return distance < max_distance;
}

// A Rigid3d whose relative rotation to `expected` is below `max_rotation_rad` radians
// and whose translation is closer than `max_translation_m` metres to expected's.
MATCHER_P3(IsNearRigid, expected, max_rotation_rad, max_translation_m,
           std::string(negation ? "is not" : "is") + " within " +
               ::testing::PrintToString(max_rotation_rad) + " rad and " +
               ::testing::PrintToString(max_translation_m) + " m of " +
               ::testing::PrintToString(expected)) {
  const double rotation = RotationDistance(arg, expected);
  const double translation = TranslationDistance(arg, expected);
  *result_listener << "rotated by " << rotation << " rad and moved by " << translation
                   << " m from it";
  return rotation < max_rotation_rad && translation < max_translation_m;
}

// For files that store a pose's 4x4 matrix exactly: the poses agree to 1e-15, what
// Rigid3d's own quaternion <-> matrix conversion can move.
inline void ExpectSamePose(const Rigid3d& a, const Rigid3d& b) {
  EXPECT_LT((a.ToMatrix4() - b.ToMatrix4()).cwiseAbs().maxCoeff(), 1e-15);
}

// Radians of `degrees`, for tolerances written in degrees.
constexpr double Degrees(double degrees) { return degrees * std::numbers::pi / 180.0; }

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

}  // namespace testing
}  // namespace hoikit
