// A ring of test cameras around the origin: camera/camera_rigs.h's RingRig with the
// fixtures' settings.
#pragma once

#include "hoikit/camera/rig.h"

namespace hoikit::testing {

// `n` cameras named cam0, cam1, ... on a circle of `radius` metres about the z axis,
// at heights alternating 0.5 and 0.9 m, looking at the origin with the z axis up;
// 1920 x 1200 pixels, f = 1400 px, distortion (k1, 0.01, 0, 0, 0).
Rig RingRig(int n, double radius = 1.2, double k1 = -0.05);

}  // namespace hoikit::testing
