#include "hoikit/testing/ring_rig.h"

#include "hoikit/camera/camera_rigs.h"

namespace hoikit::testing {

Rig RingRig(int n, double radius, double k1) {
  RingRigOptions options;
  options.num_cameras = n;
  options.radius_m = radius;
  options.low_height_m = 0.5;
  options.high_height_m = 0.9;
  options.target = Eigen::Vector3d::Zero();
  options.width = 1920;
  options.height = 1200;
  options.focal_px = 1400.0;
  options.k1 = k1;
  options.k2 = 0.01;
  options.name_digits = 1;
  return hoikit::RingRig(options);
}

}  // namespace hoikit::testing
