// Rotation conversions tested as mathematics: the meaning of each Euler convention,
// the seed 000 equivalence (Eq. 7-8), round trips over random samples, gimbal lock.
#include "hoikit/geometry/rotation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "hoikit/testing/matchers.h"
#include "hoikit/testing/random.h"

namespace hoikit {
namespace {

using testing::MaxAbsDiff;
using testing::RandomRotation;
using testing::Uniform;
using testing::WrapAngle;
// Matrix entries are O(1); a few units in the last place of 1.
constexpr double kRound = 4e-15;

Eigen::Matrix3d About(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}
const Eigen::Vector3d kX = Eigen::Vector3d::UnitX();
const Eigen::Vector3d kY = Eigen::Vector3d::UnitY();
const Eigen::Vector3d kZ = Eigen::Vector3d::UnitZ();

TEST(Euler, KnownQuarterTurns) {
  // A 90 degree yaw turns x into y; a 90 degree pitch turns z into x; a 90 degree roll
  // turns y into z (right-handed, active).
  const Eigen::Matrix3d yaw = RotationFromEuler(EulerIntrinsicZYX{.yaw = std::numbers::pi / 2});
  EXPECT_LT(MaxAbsDiff(yaw * kX, kY), kRound);
  EXPECT_LT(MaxAbsDiff(yaw * kY, -kX), kRound);
  const Eigen::Matrix3d pitch = RotationFromEuler(EulerIntrinsicZYX{.pitch = std::numbers::pi / 2});
  EXPECT_LT(MaxAbsDiff(pitch * kZ, kX), kRound);
  const Eigen::Matrix3d roll = RotationFromEuler(EulerExtrinsicXYZ{.roll = std::numbers::pi / 2});
  EXPECT_LT(MaxAbsDiff(roll * kY, kZ), kRound);
  // Intrinsic yaw 90, then pitch 90 about the new y (the old -x): the body's x axis
  // ends up along the fixed -z and its z axis along the fixed y.
  const Eigen::Matrix3d yp =
      RotationFromEuler(EulerIntrinsicZYX{.yaw = std::numbers::pi / 2, .pitch = std::numbers::pi / 2});
  EXPECT_LT(MaxAbsDiff(yp * kX, -kZ), kRound);
  EXPECT_LT(MaxAbsDiff(yp * kZ, kY), kRound);
  const EulerIntrinsicZYX e = EulerIntrinsicZYXFromRotation(yaw);
  EXPECT_NEAR(e.yaw, std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(e.pitch, 0.0, 1e-15);
  EXPECT_NEAR(e.roll, 0.0, 1e-15);
}

TEST(Euler, IntrinsicZYXRotatesAboutMovingAxes) {
  std::mt19937 rng(11);
  for (int i = 0; i < 2000; ++i) {
    const EulerIntrinsicZYX e{Uniform(rng, -std::numbers::pi, std::numbers::pi), Uniform(rng, -std::numbers::pi / 2, std::numbers::pi / 2),
                              Uniform(rng, -std::numbers::pi, std::numbers::pi)};
    // Build the body frame step by step: each turn is about an axis of the frame as it
    // is after the previous turns, expressed in the fixed frame.
    Eigen::Matrix3d frame = About(kZ, e.yaw);
    frame = About(frame * kY, e.pitch) * frame;
    frame = About(frame * kX, e.roll) * frame;
    EXPECT_LT(MaxAbsDiff(RotationFromEuler(e), frame), 1e-14);
  }
}

TEST(Euler, ExtrinsicXYZRotatesAboutFixedAxes) {
  std::mt19937 rng(12);
  for (int i = 0; i < 2000; ++i) {
    const EulerExtrinsicXYZ e{Uniform(rng, -std::numbers::pi, std::numbers::pi), Uniform(rng, -std::numbers::pi / 2, std::numbers::pi / 2),
                              Uniform(rng, -std::numbers::pi, std::numbers::pi)};
    const Eigen::Vector3d p = testing::RandomUnitVector(rng);
    // Turn the point about the fixed x, then the fixed y, then the fixed z.
    const Eigen::Vector3d moved =
        About(kZ, e.yaw) * (About(kY, e.pitch) * (About(kX, e.roll) * p));
    EXPECT_LT(MaxAbsDiff(RotationFromEuler(e) * p, moved), 1e-14);
  }
}

// Seed 000, text after Eq. 8: extrinsic x-y-z rotations by (alpha, beta, gamma) equal
// intrinsic z-y-x rotations by (gamma, beta, alpha).
TEST(Euler, Seed000ExtrinsicXYZEqualsIntrinsicZYX) {
  std::mt19937 rng(13);
  for (int i = 0; i < 5000; ++i) {
    const double alpha = Uniform(rng, -std::numbers::pi, std::numbers::pi), beta = Uniform(rng, -std::numbers::pi, std::numbers::pi),
                 gamma = Uniform(rng, -std::numbers::pi, std::numbers::pi);
    const EulerExtrinsicXYZ extrinsic{.roll = alpha, .pitch = beta, .yaw = gamma};
    const EulerIntrinsicZYX intrinsic{.yaw = gamma, .pitch = beta, .roll = alpha};
    EXPECT_LT(MaxAbsDiff(RotationFromEuler(extrinsic), RotationFromEuler(intrinsic)),
              kRound);
    const EulerIntrinsicZYX converted = ToIntrinsicZYX(extrinsic);
    EXPECT_EQ(converted.yaw, gamma);
    EXPECT_EQ(converted.pitch, beta);
    EXPECT_EQ(converted.roll, alpha);
    const EulerExtrinsicXYZ back = ToExtrinsicXYZ(converted);
    EXPECT_EQ(back.roll, alpha);
    EXPECT_EQ(back.pitch, beta);
    EXPECT_EQ(back.yaw, gamma);
  }
}

// What rotation.h says about the printed Eq. 7-8: the product Rx(a) Ry(b) Rz(g) of
// Eq. 8 is the transpose of Eq. 7 only with negated angles, and it is not the extrinsic
// x-y-z rotation; the printed expansion of Eq. 7 drops terms.
TEST(Euler, Seed000PrintedEquationsAsDocumented) {
  std::mt19937 rng(14);
  for (int i = 0; i < 1000; ++i) {
    const double a = Uniform(rng, -std::numbers::pi, std::numbers::pi), b = Uniform(rng, -1.5, 1.5),
                 g = Uniform(rng, -std::numbers::pi, std::numbers::pi);
    const Eigen::Matrix3d eq7 = About(kZ, g) * About(kY, b) * About(kX, a);
    EXPECT_LT(MaxAbsDiff(RotationFromEuler(EulerIntrinsicZYX{g, b, a}), eq7), 1e-14);
    EXPECT_LT(MaxAbsDiff(eq7.transpose(), About(kX, -a) * About(kY, -b) * About(kZ, -g)),
              1e-14);
  }
  const double a = 0.3, b = -0.4, g = 1.1;
  const Eigen::Matrix3d eq8_product = About(kX, a) * About(kY, b) * About(kZ, g);
  EXPECT_GT(MaxAbsDiff(eq8_product, RotationFromEuler(EulerExtrinsicXYZ{a, b, g})), 0.1);
  EXPECT_GT(
      MaxAbsDiff(eq8_product, RotationFromEuler(EulerIntrinsicZYX{g, b, a}).transpose()),
      0.1);
  const double printed_r12 = std::cos(g) * std::sin(b) * std::sin(a);
  const double r12 = RotationFromEuler(EulerIntrinsicZYX{g, b, a})(0, 1);
  EXPECT_NEAR(r12, printed_r12 - std::sin(g) * std::cos(a), kRound);
  EXPECT_GT(std::abs(r12 - printed_r12), 0.1);
}

TEST(Euler, OutputIsARotation) {
  std::mt19937 rng(15);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Matrix3d r = RotationFromEuler(EulerIntrinsicZYX{
        Uniform(rng, -10, 10), Uniform(rng, -10, 10), Uniform(rng, -10, 10)});
    EXPECT_LT(MaxAbsDiff(r * r.transpose(), Eigen::Matrix3d::Identity()), kRound);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-15);
  }
}

TEST(Euler, AnglesRoundTripAwayFromGimbalLock) {
  std::mt19937 rng(16);
  for (int i = 0; i < 10000; ++i) {
    const EulerIntrinsicZYX e{Uniform(rng, -std::numbers::pi, std::numbers::pi),
                              Uniform(rng, -std::numbers::pi / 2 + 1e-3, std::numbers::pi / 2 - 1e-3),
                              Uniform(rng, -std::numbers::pi, std::numbers::pi)};
    const EulerIntrinsicZYX back = EulerIntrinsicZYXFromRotation(RotationFromEuler(e));
    EXPECT_NEAR(back.yaw, e.yaw, 1e-11);
    EXPECT_NEAR(back.pitch, e.pitch, 1e-11);
    EXPECT_NEAR(back.roll, e.roll, 1e-11);
    const EulerExtrinsicXYZ x = EulerExtrinsicXYZFromRotation(RotationFromEuler(e));
    EXPECT_NEAR(x.yaw, e.yaw, 1e-11);
    EXPECT_NEAR(x.pitch, e.pitch, 1e-11);
    EXPECT_NEAR(x.roll, e.roll, 1e-11);
  }
}

TEST(Euler, MatrixRoundTripAndRangesOverSO3) {
  std::mt19937 rng(17);
  for (int i = 0; i < 10000; ++i) {
    const Eigen::Matrix3d r = RandomRotation(rng);
    const EulerIntrinsicZYX e = EulerIntrinsicZYXFromRotation(r);
    EXPECT_LT(MaxAbsDiff(RotationFromEuler(e), r), 1e-14);
    EXPECT_GE(e.pitch, -std::numbers::pi / 2);
    EXPECT_LE(e.pitch, std::numbers::pi / 2);
    EXPECT_GT(e.yaw, -std::numbers::pi);
    EXPECT_LE(e.yaw, std::numbers::pi);
    EXPECT_GT(e.roll, -std::numbers::pi);
    EXPECT_LE(e.roll, std::numbers::pi);
    EXPECT_LT(MaxAbsDiff(RotationFromEuler(EulerExtrinsicXYZFromRotation(r)), r), 1e-14);
  }
}

// Pitch exactly +-90 degrees: roll = 0 by convention and yaw carries yaw - roll
// (pitch = +90) or yaw + roll (pitch = -90).
TEST(Euler, GimbalLockExact) {
  std::mt19937 rng(18);
  for (const double sign : {1.0, -1.0}) {
    for (int i = 0; i < 2000; ++i) {
      const EulerIntrinsicZYX e{Uniform(rng, -std::numbers::pi, std::numbers::pi), sign * std::numbers::pi / 2,
                                Uniform(rng, -std::numbers::pi, std::numbers::pi)};
      const Eigen::Matrix3d r = RotationFromEuler(e);
      const EulerIntrinsicZYX back = EulerIntrinsicZYXFromRotation(r);
      EXPECT_EQ(back.roll, 0.0);
      EXPECT_NEAR(back.pitch, sign * std::numbers::pi / 2, 1e-15);
      EXPECT_NEAR(WrapAngle(back.yaw - (e.yaw - sign * e.roll)), 0.0, 1e-14);
      EXPECT_LT(MaxAbsDiff(RotationFromEuler(back), r), 1e-14);
    }
  }
  // A matrix with exact zeros (pitch = 90, yaw = roll = 0 written out by hand).
  Eigen::Matrix3d locked;
  locked << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  const EulerIntrinsicZYX e = EulerIntrinsicZYXFromRotation(locked);
  EXPECT_EQ(e.roll, 0.0);
  EXPECT_EQ(e.yaw, 0.0);
  EXPECT_EQ(e.pitch, std::numbers::pi / 2);
}

// Within 1e-9 (and closer) of the lock the individual angles are ill-conditioned, but
// pitch is exact and the matrix round trip holds to double precision.
TEST(Euler, NearGimbalLock) {
  std::mt19937 rng(19);
  for (const double delta : {1e-6, 1e-9, -1e-9, 1e-12, 1e-13, 1e-15}) {
    for (const double sign : {1.0, -1.0}) {
      for (int i = 0; i < 500; ++i) {
        const EulerIntrinsicZYX e{Uniform(rng, -std::numbers::pi, std::numbers::pi), sign * (std::numbers::pi / 2 - delta),
                                  Uniform(rng, -std::numbers::pi, std::numbers::pi)};
        const Eigen::Matrix3d r = RotationFromEuler(e);
        const EulerIntrinsicZYX back = EulerIntrinsicZYXFromRotation(r);
        // Inside the lock threshold, dropping roll costs up to kGimbalLockCosPitch.
        const double tolerance =
            std::abs(delta) < kGimbalLockCosPitch ? 2 * kGimbalLockCosPitch : kRound;
        EXPECT_LT(MaxAbsDiff(RotationFromEuler(back), r), tolerance) << delta;
        EXPECT_LE(std::abs(back.pitch), std::numbers::pi / 2);
        // Beyond 90 degrees (delta < 0) the same rotation has pitch 90 - |delta|.
        EXPECT_NEAR(back.pitch, sign * (std::numbers::pi / 2 - std::abs(delta)), 1e-15) << delta;
      }
    }
  }
}

TEST(AngleAxis, MatchesEigenAndRoundTrips) {
  std::mt19937 rng(21);
  for (int i = 0; i < 10000; ++i) {
    const Eigen::Vector3d axis = testing::RandomUnitVector(rng);
    const double angle = Uniform(rng, 0.0, std::numbers::pi - 1e-6);
    const Eigen::Vector3d aa = axis * angle;
    const Eigen::Matrix3d r = RotationFromAngleAxis(aa);
    EXPECT_LT(MaxAbsDiff(r, About(axis, angle)), kRound);
    EXPECT_LT(MaxAbsDiff(AngleAxisFromRotation(r), aa), 1e-12);
    EXPECT_NEAR(RotationAngle(r), angle, 1e-12);
    EXPECT_LT(MaxAbsDiff(RotationFromQuaternion(QuaternionFromAngleAxis(aa)), r), kRound);
    EXPECT_LT(MaxAbsDiff(AngleAxisFromQuaternion(QuaternionFromRotation(r)), aa), 1e-12);
  }
}

TEST(AngleAxis, MatrixRoundTripOverSO3) {
  std::mt19937 rng(22);
  for (int i = 0; i < 10000; ++i) {
    const Eigen::Matrix3d r = RandomRotation(rng);
    const Eigen::Vector3d aa = AngleAxisFromRotation(r);
    EXPECT_LE(aa.norm(), std::numbers::pi + 1e-15);
    EXPECT_LT(MaxAbsDiff(RotationFromAngleAxis(aa), r), 1e-14);
  }
}

TEST(AngleAxis, TinyAngles) {
  EXPECT_EQ(AngleAxisFromRotation(Eigen::Matrix3d::Identity()), Eigen::Vector3d::Zero());
  EXPECT_EQ(RotationFromAngleAxis(Eigen::Vector3d::Zero()), Eigen::Matrix3d::Identity());
  std::mt19937 rng(23);
  for (const double angle : {1e-15, 1e-12, 1e-9, 1e-6, 1e-4, 1e-3}) {
    const Eigen::Vector3d aa = testing::RandomUnitVector(rng) * angle;
    const Eigen::Matrix3d r = RotationFromAngleAxis(aa);
    EXPECT_LT(MaxAbsDiff(r, About(aa, angle)), 4e-16);
    // The off-diagonal terms carry the angle to full relative precision.
    EXPECT_LT((AngleAxisFromRotation(r) - aa).norm(), 1e-14 * angle) << angle;
  }
}

TEST(AngleAxis, NearHalfTurn) {
  std::mt19937 rng(24);
  for (const double delta : {0.0, 1e-12, 1e-9, 1e-6}) {
    for (int i = 0; i < 500; ++i) {
      const Eigen::Vector3d axis = testing::RandomUnitVector(rng);
      const Eigen::Matrix3d r = About(axis, std::numbers::pi - delta);
      const Eigen::Vector3d aa = AngleAxisFromRotation(r);
      EXPECT_NEAR(aa.norm(), std::numbers::pi - delta, 1e-14) << delta;
      // At pi the axis sign is arbitrary; the rotation is not.
      EXPECT_LT(MaxAbsDiff(RotationFromAngleAxis(aa), r), 1e-14) << delta;
      EXPECT_NEAR(std::abs(aa.normalized().dot(axis)), 1.0, 1e-12);
    }
  }
}

TEST(Quaternion, SignDoesNotMatter) {
  std::mt19937 rng(25);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Quaterniond q(RandomRotation(rng));
    Eigen::Quaterniond minus = q;
    minus.coeffs() = -q.coeffs();
    EXPECT_LT(MaxAbsDiff(AngleAxisFromQuaternion(q), AngleAxisFromQuaternion(minus)),
              kRound);
    EXPECT_LT(MaxAbsDiff(RotationFromQuaternion(minus), q.toRotationMatrix()), kRound);
  }
}

}  // namespace
}  // namespace hoikit
