#include "hoikit/geometry/look_at.h"

#include <gtest/gtest.h>

#include <random>

#include "hoikit/testing/random.h"

namespace hoikit {
namespace {

using testing::RandomUnitVector;
using testing::Uniform;

// Properties for random placements: a rotation, the eye at the camera centre, the
// target on the optical axis in front, `up` in the image's upper half-plane with no
// sideways component (no roll).
TEST(CamFromWorldLookingAt, PlacesTheCameraAsDocumented) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d eye = RandomUnitVector(rng) * Uniform(rng, 0.1, 3.0);
    const Eigen::Vector3d target = RandomUnitVector(rng) * Uniform(rng, 0.0, 0.5);
    Eigen::Vector3d up = RandomUnitVector(rng);
    const Eigen::Vector3d sight = (target - eye).normalized();
    if (std::abs(up.dot(sight)) > 0.99) continue;
    const Rigid3d cam_from_world = CamFromWorldLookingAt(eye, target, up);
    const Eigen::Matrix3d r = cam_from_world.RotationMatrix();
    EXPECT_NEAR((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    EXPECT_NEAR((cam_from_world * eye).norm(), 0.0, 1e-12);
    const Eigen::Vector3d target_in_cam = cam_from_world * target;
    EXPECT_NEAR(target_in_cam.head<2>().norm(), 0.0, 1e-12);
    EXPECT_NEAR(target_in_cam.z(), (target - eye).norm(), 1e-12);
    const Eigen::Vector3d up_in_cam = r * up;
    EXPECT_NEAR(up_in_cam.x(), 0.0, 1e-12);  // no roll
    EXPECT_LT(up_in_cam.y(), 0.0);           // image y is down
  }
}

TEST(CamFromWorldLookingAt, IsTheInverseOfWorldFromCamRotation) {
  const Eigen::Vector3d eye(0.3, -0.2, 0.9), target(0.0, 0.1, 0.0), up(0, 0, 1);
  const Eigen::Matrix3d world_from_cam = WorldFromCamRotationLookingAt(eye, target, up);
  const Rigid3d cam_from_world = CamFromWorldLookingAt(eye, target, up);
  EXPECT_NEAR((cam_from_world.RotationMatrix() * world_from_cam -
               Eigen::Matrix3d::Identity())
                  .norm(),
              0.0, 1e-12);
  EXPECT_NEAR((world_from_cam.col(2) - (target - eye).normalized()).norm(), 0.0, 1e-15);
}

TEST(CamFromWorldLookingAt, UpAlongTheLineOfSightStillGivesARotation) {
  const Rigid3d cam_from_world = CamFromWorldLookingAt(
      Eigen::Vector3d(0, 0, 2), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  const Eigen::Matrix3d r = cam_from_world.RotationMatrix();
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  EXPECT_NEAR((r.row(2).transpose() - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace hoikit
