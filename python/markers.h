// Marker correspondences from arrays, shared by markers.cc and body_pose.cc.
#pragma once

#include <vector>

#include "arrays.h"
#include "hoikit/markers/marker_pnp.h"

namespace hoikit::python {

// Markers from corners (M, 4, 3) in the world (or body) frame and (M, 4, 2) pixels, in
// ArUco corner order; ids (M,) default 0..M-1; sigmas (M, 4) pixels, default 0 (unknown).
std::vector<MarkerCorrespondence> Markers(py::handle corners_3d, py::handle corners_px,
                                          py::handle ids, py::handle sigmas);

}  // namespace hoikit::python
