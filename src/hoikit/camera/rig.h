// Rig: named cameras, each with intrinsics and its pose cam_from_box (the rig frame is
// the acquisition box's frame; for a board-calibrated rig it is the reference camera).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/geometry/rigid3.h"

namespace hoikit {

struct RigCamera {
  std::string name;
  Camera camera;
  Rigid3d cam_from_rig;  // cam_from_box for an acquisition box
};

struct Rig {
  std::vector<RigCamera> cameras;  // in a stable, user-given order

  const RigCamera* Find(const std::string& name) const;
  RigCamera* Find(const std::string& name);
  std::vector<std::string> Names() const;
};

}  // namespace hoikit
