// One hand's 2D keypoints per frame from arrays, shared by the ranging bindings.
#pragma once

#include <string>
#include <vector>

#include "arrays.h"
#include "hoikit/hand/keypoints.h"

namespace hoikit::python {

// "right" / "left"; ValueError otherwise.
HandSide SideByName(const std::string& side);

// keypoints_px (F, 21, 2) as detected (distorted), scores (F, 21) or None (all 1).
std::vector<HandDetection> HandDetections(py::handle keypoints_px, py::handle scores,
                                          const std::string& side);

}  // namespace hoikit::python
