// The box markers' reprojection residuals per camera, written by `hoikit locate` beside
// the rig (SESSION/results/marker_residuals.csv; seed 004 Table 6.2 per marker):
//
//   camera,marker_id,observations,rejected,rms_px,max_px
//   # Per camera and box marker at the located pose: inlier observations (images), ...
//   cam0,0,20,0,0.21,0.48
//   cam0,1,19,1,0.35,0.9
//
// One row per camera and box-map marker id it detected, cameras in session order and
// ids ascending: `observations` the inlier observations (one per capture image the
// marker was detected in and kept), `rejected` the observations dropped as outliers
// (calib/extrinsics.h), `rms_px` and `max_px` the RMS and the largest of the inlier
// observations' corner reprojection errors in pixels (4 corners each; 0 when
// observations is 0). Cameras that were not located have no rows.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/calib/extrinsics.h"

namespace hoikit {

struct MarkerResidualsRow {
  std::string camera;
  MarkerResiduals marker;
};

// SESSION/results/marker_residuals.csv, given SESSION/results.
std::filesystem::path MarkerResidualsCsvPath(const std::filesystem::path& results_dir);

// Atomic. A camera that is not a plain name, a negative count or id, or a non-finite
// or negative figure is Error(kInternal) naming the row's camera and id.
void WriteMarkerResidualsCsv(const std::filesystem::path& path,
                             const std::vector<MarkerResidualsRow>& rows);
// In file order. Errors (kBadInput) name the file, line and column: a camera that is
// not a plain name, a negative id or count, a negative figure, max_px below rms_px,
// non-zero figures without observations, a (marker_id, camera) given twice.
std::vector<MarkerResidualsRow> ReadMarkerResidualsCsv(const std::filesystem::path& path);

}  // namespace hoikit
