#include "hoikit/detect/hand_region.h"

#include <gtest/gtest.h>

#include <numbers>

namespace hoikit {
namespace {


TEST(UprightRotation, FingerDirectionBecomesCropUp) {
  const Eigen::Vector2d wrist(100, 100);
  EXPECT_NEAR(UprightRotation(wrist, {100, 50}), 0.0, 1e-12);             // fingers up
  EXPECT_NEAR(UprightRotation(wrist, {150, 100}), std::numbers::pi / 2, 1e-12);        // right
  EXPECT_NEAR(UprightRotation(wrist, {50, 100}), -std::numbers::pi / 2, 1e-12);        // left
  EXPECT_NEAR(std::abs(UprightRotation(wrist, {100, 150})), std::numbers::pi, 1e-12);  // down
  // Property: the crop's up axis, R * (0, -1), points from wrist to fingers.
  for (double a = -3.0; a < 3.0; a += 0.4) {
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    const Eigen::Vector2d up =
        RotationMatrix(UprightRotation(wrist, wrist + 30 * dir)) * Eigen::Vector2d(0, -1);
    EXPECT_TRUE(up.isApprox(dir, 1e-12)) << a;
  }
}

TEST(HandRegionFromPalm, EnlargedSquareShiftedTowardsTheFingers) {
  PalmDetection palm;
  palm.center = {200, 200};
  palm.size = {50, 40};
  palm.keypoints[kPalmWrist] = {180, 200};      // wrist on the left
  palm.keypoints[kPalmMiddleMcp] = {220, 200};  // fingers point right
  const CropRegion r = HandRegionFromPalm(palm);
  EXPECT_NEAR(r.rotation, std::numbers::pi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(r.width, 2.6 * 50);
  EXPECT_DOUBLE_EQ(r.height, 2.6 * 50);
  // shift_y = -0.5 of the box height along the crop's y axis, i.e. towards the fingers.
  EXPECT_TRUE(r.center.isApprox(Eigen::Vector2d(220, 200), 1e-12));
}

std::array<Eigen::Vector2d, kNumHandKeypoints> UprightHand() {
  // A schematic open hand, wrist at the bottom, fingers up (pixels).
  std::array<Eigen::Vector2d, kNumHandKeypoints> p;
  p[kWrist] = {0, 0};
  const double base_x[5] = {-30, -15, 0, 15, 30};
  for (int f = 0; f < 5; ++f) {
    for (int j = 0; j < 4; ++j) {
      p[1 + 4 * f + j] = {base_x[f] * (1 + 0.1 * j),
                          -40.0 - 20.0 * j + (f == 0 ? 25 : 0)};
    }
  }
  return p;
}

TEST(HandRegionFromLandmarks, UprightHandGivesUnrotatedSquareAboveTheWrist) {
  const CropRegion r = HandRegionFromLandmarks(UprightHand());
  EXPECT_NEAR(r.rotation, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.width, r.height);
  EXPECT_LT(r.center.y(), 0.0);
  EXPECT_GT(r.width, 2.0 * 60);  // at least twice the palm-and-lower-finger extent
}

TEST(HandRegionFromLandmarks, EquivariantUnderRotationAndTranslation) {
  const CropRegion base = HandRegionFromLandmarks(UprightHand());
  for (double a : {0.3, 1.2, -2.0, 3.0}) {
    const Eigen::Matrix2d rot = RotationMatrix(a);
    const Eigen::Vector2d shift(400, 300);
    auto moved = UprightHand();
    for (auto& q : moved) q = rot * q + shift;
    const CropRegion r = HandRegionFromLandmarks(moved);
    EXPECT_NEAR(NormalizeRadians(r.rotation - base.rotation - a), 0.0, 1e-9) << a;
    EXPECT_NEAR(r.width, base.width, 1e-9) << a;
    EXPECT_TRUE(r.center.isApprox(rot * base.center + shift, 1e-9)) << a;
  }
}

}  // namespace
}  // namespace hoikit
