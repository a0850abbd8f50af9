#include <cmath>
#include <numbers>

#include "hoikit/sim/hands_multiview_world.h"

namespace hoikit {
namespace {

// cam_from_rig of a camera at `center` looking at `target`, image x roughly along
// `right_hint` (OpenCV axes: x right, y down, z forward).
Rigid3d LookAt(const Eigen::Vector3d& center, const Eigen::Vector3d& target,
               const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = (target - center).normalized();
  Eigen::Vector3d x = z.cross(up);
  if (x.norm() < 1e-9) x = z.unitOrthogonal();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d rig_from_cam;
  rig_from_cam << x, y, z;
  const Eigen::Matrix3d cam_from_rig = rig_from_cam.transpose();
  return Rigid3d(cam_from_rig, -cam_from_rig * center);
}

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

Rig RingRig(int num_cameras, double radius) {
  Rig rig;
  const Eigen::Vector3d target(0.0, 0.0, 0.15);
  for (int i = 0; i < num_cameras; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / num_cameras;
    const Eigen::Vector3d center(radius * std::cos(angle), radius * std::sin(angle),
                                 i % 2 == 0 ? 0.55 : 0.95);
    char name[16];
    std::snprintf(name, sizeof(name), "cam%02d", i);
    rig.cameras.push_back(MakeCamera(name, 2048, 1536, 1800.0, -0.08, 0.02,
                                     LookAt(center, target, Eigen::Vector3d::UnitZ())));
  }
  return rig;
}

Rig BoxRig() {
  // Box frame of seed 004 (sim/box_world.h): origin at the box centre, z up; cameras
  // 0.25 m from the centre on the left (-x), right (+x), top (+z) and front (-y)
  // panels, wide lenses.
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
                                     LookAt(c.position, centre, c.up)));
  }
  return rig;
}

}  // namespace hoikit
