// Option parsing shared by the hoikit range files.
#pragma once

#include <string>

#include "hoikit/geometry/rotation.h"

namespace hoikit::cli {

// "yaw,pitch,roll" in degrees (intrinsic z-y-x, world_from_cam) → radians; empty → 0.
// Throws Error(kUsage) on anything else.
EulerIntrinsicZYX ParseDevice(const std::string& text);

}  // namespace hoikit::cli
