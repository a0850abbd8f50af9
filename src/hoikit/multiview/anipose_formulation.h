// aniposelib's triangulate_optim (aniposelib/cameras.py, CameraGroup.optim_points) with
// its default arguments, expressed as SmoothTriangulationOptions, so that the same solver
// runs both formulations on the same data:
//
//   - 2D term on every detection (triangulate_optim's default, init_ransac = False) or
//     on the views the triangulation kept (init_ransac = True), in unnormalised pixels
//     (sigma 1 px), each axis transformed by soft-l1 with reproj_error_threshold 15 px;
//   - first differences (n_deriv_smooth = 1) weighted by scale_smooth / mean |dx| with
//     scale_smooth = 4 and dx the per-frame change of every coordinate of the
//     interpolated, median-filtered (7 frames) per-frame points: as a velocity prior,
//     sigma_v = mean |dx| / (scale_smooth * frame interval);
//   - no length constraints (constraints = [] by default);
//   - every gap between triangulated frames filled; scipy's ftol = 1e-3.
// Differences that remain: aniposelib starts from a DLT on every detection, here from
// the RANSAC triangulation; its ends of a track are held constant, here left missing.
#pragma once

#include <span>

#include "hoikit/multiview/hand_batch.h"
#include "hoikit/multiview/smooth_triangulation.h"

namespace hoikit {

struct AniposeDefaults {
  double scale_smooth = 4.0;
  double reproj_error_threshold_px = 15.0;
  int median_filter_frames = 7;
  bool init_ransac = false;
};

SmoothTriangulationOptions AniposeLikeOptions(const HandBatch& hands,
                                              std::span<const double> row_time,
                                              const BatchTriangulation& per_frame,
                                              const AniposeDefaults& defaults = {});

}  // namespace hoikit
