#include "hoikit/testing/ring_rig.h"

#include <cmath>
#include <numbers>
#include <string>

#include "hoikit/geometry/look_at.h"

namespace hoikit::testing {

Rig RingRig(int n, double radius, double k1) {
  Rig rig;
  for (int i = 0; i < n; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / n;
    const Eigen::Vector3d center(radius * std::cos(angle), radius * std::sin(angle),
                                 i % 2 == 0 ? 0.5 : 0.9);
    RigCamera camera;
    camera.name = "cam" + std::to_string(i);
    camera.camera =
        Camera::Pinhole(CameraModel::kOpenCV, 1920, 1200, 1400, 1400, 959.5, 599.5);
    camera.camera.SetDistortion({k1, 0.01, 0.0, 0.0, 0.0});
    camera.cam_from_rig = CamFromWorldLookingAt(center, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
    rig.cameras.push_back(camera);
  }
  return rig;
}

}  // namespace hoikit::testing
