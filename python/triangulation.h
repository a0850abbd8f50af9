// Shared by the triangulation bindings (triangulation.cc, robust_triangulation.cc,
// smoothing.cc): detections given as arrays, and the robust result as arrays.
#pragma once

#include <pybind11/pybind11.h>

#include <vector>

#include "arrays.h"
#include "hoikit/multiview/batch_triangulation.h"
#include "hoikit/multiview/view_set.h"

namespace hoikit::python {

// The detections of P points in the V views of `views`: pixels (P, V, 2) and scores
// (P, V) or none. A view has no detection of a point when its score is <= 0 or, without
// scores, when its pixel is NaN (aniposelib's convention); a NaN pixel with a positive
// score is refused (ValueError naming the point and view).
struct PixelObservations {
  PointBatch batch;
  std::vector<std::vector<int>> views_of_point;  // observation i of point p: its view
  long undistortion_failures = 0;  // detections outside the lens model's valid region
};
PixelObservations BuildPointBatch(const ViewSet& views, py::handle pixels, py::handle scores);

// The robust result as arrays (points_in_rig (P, 3), ok (P,), status (P,), valid (P, V),
// num_valid, reprojection_error_px, num_hypotheses) plus the summary.
py::object RobustResult(const BatchTriangulation& result, const PixelObservations& obs,
                        int num_views);

void BindRobust(py::module_& m);

}  // namespace hoikit::python
