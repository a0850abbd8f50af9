// Standard camera rigs, in memory: the synthetic worlds' rigs and the test fixtures'
// (testing/ring_rig.h is RingRig with the fixtures' settings):
//
//   RingRig   cameras on a circle around a table, alternately low and high, all looking
//             at one point (TACO's 12 allocentric cameras); OpenCV cameras with radial
//             distortion, named cam00, cam01, ... (RingRigOptions::name_digits).
//   BoxRig    seed 004's 0.5 m acquisition box: four wide-lens cameras at the centres of
//             the left, right, top and front panels looking at the box centre.
//
// Rig frame: z up, metres; the ring's centre (the table's) at the origin, the box's
// centre at the origin (sim/box_world.h). Each camera is placed with
// CamFromWorldLookingAt (geometry/look_at.h), so its image is upright with respect
// to z (the top camera of the box: to +y).
#pragma once

#include <Eigen/Core>

#include "hoikit/camera/rig.h"

namespace hoikit {

struct RingRigOptions {
  int num_cameras = 12;
  double radius_m = 1.1;  // horizontal distance of every camera from the z axis
  // Heights above the table: even-numbered cameras low, odd ones high (metres).
  double low_height_m = 0.55;
  double high_height_m = 0.95;
  // The point every camera looks at (rig frame, metres).
  Eigen::Vector3d target = Eigen::Vector3d(0.0, 0.0, 0.15);
  // Every camera: image size (pixels), focal length (pixels; principal point at the
  // image centre) and OpenCV radial distortion k1, k2.
  int width = 2048;
  int height = 1536;
  double focal_px = 1800.0;
  double k1 = -0.08;
  double k2 = 0.02;
  // Camera names are "cam" and the index zero-padded to this many digits.
  int name_digits = 2;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

Rig RingRig(const RingRigOptions& options = {});
Rig BoxRig();

}  // namespace hoikit
