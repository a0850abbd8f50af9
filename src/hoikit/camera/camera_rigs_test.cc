#include "hoikit/camera/camera_rigs.h"

#include <gtest/gtest.h>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

TEST(RingRig, EveryCameraLooksAtTheTargetFromItsHeight) {
  RingRigOptions options;
  options.num_cameras = 5;
  options.target = Eigen::Vector3d(0.1, -0.2, 0.3);
  const Rig rig = RingRig(options);
  ASSERT_EQ(rig.cameras.size(), 5u);
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const RigCamera& c = rig.cameras[i];
    EXPECT_EQ(c.name, "cam0" + std::to_string(i));
    const Eigen::Vector3d target_in_cam = c.cam_from_rig * options.target;
    ASSERT_GT(target_in_cam.z(), 0.0);
    const Eigen::Vector2d pixel = c.camera.ImgFromCam(target_in_cam);
    EXPECT_NEAR(pixel.x(), 0.5 * (options.width - 1), 1e-9);
    EXPECT_NEAR(pixel.y(), 0.5 * (options.height - 1), 1e-9);
    const Eigen::Vector3d centre = c.cam_from_rig.Inverse().translation;
    EXPECT_NEAR(centre.head<2>().norm(), options.radius_m, 1e-12);
    EXPECT_NEAR(centre.z(), i % 2 == 0 ? options.low_height_m : options.high_height_m,
                1e-12);
    // Upright: the rig's z axis points up in the image (towards smaller y).
    const Eigen::Vector2d above =
        c.camera.ImgFromCam(c.cam_from_rig * (options.target + 0.05 * Eigen::Vector3d::UnitZ()));
    EXPECT_LT(above.y(), pixel.y());
  }
}

TEST(RingRig, NamesHaveTheAskedDigitsAndBadOptionsAreRefused) {
  RingRigOptions options;
  options.num_cameras = 2;
  options.name_digits = 1;
  EXPECT_EQ(RingRig(options).cameras[1].name, "cam1");
  options.focal_px = 0.0;
  EXPECT_THROW(RingRig(options), Error);
}

TEST(BoxRig, FourCamerasOnThePanelsLookAtTheBoxCentre) {
  const Rig rig = BoxRig();
  ASSERT_EQ(rig.cameras.size(), 4u);
  for (const RigCamera& c : rig.cameras) {
    const Eigen::Vector3d centre_in_cam = c.cam_from_rig * Eigen::Vector3d::Zero();
    EXPECT_NEAR(centre_in_cam.z(), 0.25, 1e-12) << c.name;
    const Eigen::Vector2d pixel = c.camera.ImgFromCam(centre_in_cam);
    EXPECT_NEAR(pixel.x(), 0.5 * (c.camera.width - 1), 1e-9) << c.name;
  }
}

}  // namespace
}  // namespace hoikit
