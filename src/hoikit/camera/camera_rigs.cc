#include "hoikit/camera/camera_rigs.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "hoikit/core/check.h"
#include "hoikit/geometry/look_at.h"

namespace hoikit {
namespace {

RigCamera MakeCamera(const std::string& name, int width, int height, double focal,
                     double k1, double k2, const Rigid3d& cam_from_rig) {
  RigCamera camera;
  camera.name = name;
  camera.camera = Camera::Pinhole(CameraModel::kOpenCV, width, height, focal, focal,
                                  0.5 * (width - 1), 0.5 * (height - 1));
  camera.camera.SetDistortion({k1, k2, 0.0, 0.0, 0.0});
  camera.cam_from_rig = cam_from_rig;
  return camera;
}

}  // namespace

void RingRigOptions::Check() const {
  HOIKIT_CHECK_OPTION(RingRigOptions, num_cameras, num_cameras >= 1);
  HOIKIT_CHECK_OPTION(RingRigOptions, radius_m, radius_m > 0.0);
  HOIKIT_CHECK_OPTION(RingRigOptions, width, width > 0);
  HOIKIT_CHECK_OPTION(RingRigOptions, height, height > 0);
  HOIKIT_CHECK_OPTION(RingRigOptions, focal_px, focal_px > 0.0);
  HOIKIT_CHECK_OPTION(RingRigOptions, name_digits, name_digits >= 1 && name_digits <= 9);
}

Rig RingRig(const RingRigOptions& options) {
  options.Check();
  Rig rig;
  for (int i = 0; i < options.num_cameras; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / options.num_cameras;
    const Eigen::Vector3d center(
        options.radius_m * std::cos(angle), options.radius_m * std::sin(angle),
        i % 2 == 0 ? options.low_height_m : options.high_height_m);
    char name[24];
    std::snprintf(name, sizeof(name), "cam%0*d", options.name_digits, i);
    rig.cameras.push_back(MakeCamera(
        name, options.width, options.height, options.focal_px, options.k1, options.k2,
        CamFromWorldLookingAt(center, options.target, Eigen::Vector3d::UnitZ())));
  }
  return rig;
}

Rig BoxRig() {
  Rig rig;
  const Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  const struct {
    const char* name;
    Eigen::Vector3d position, up;
  } cameras[] = {{"left", {-0.25, 0, 0}, Eigen::Vector3d::UnitZ()},
                 {"right", {0.25, 0, 0}, Eigen::Vector3d::UnitZ()},
                 {"top", {0, 0, 0.25}, Eigen::Vector3d::UnitY()},
                 {"front", {0, -0.25, 0}, Eigen::Vector3d::UnitZ()}};
  for (const auto& c : cameras) {
    rig.cameras.push_back(MakeCamera(c.name, 1280, 960, 520.0, -0.2, 0.04,
                                     CamFromWorldLookingAt(c.position, centre, c.up)));
  }
  return rig;
}

}  // namespace hoikit
