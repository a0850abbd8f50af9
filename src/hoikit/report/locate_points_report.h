// What `hoikit locate-points` prints: per camera the inliers, RMS reprojection error
// and the outliers it named, then per point the residual (pixels); and the JSON form.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/locate_points_stage.h"

namespace hoikit {

void PrintLocatePoints(const LocatePointsSummary& summary, FILE* out);
// {"points": N, "cameras": {NAME: {cam_from_world (4x4 row-major), rms_px, inliers,
// outlier_ids, unknown_ids, residuals: [{id, du_px, dv_px, error_px, inlier}]}},
// "failed": {NAME: {error}}, "output", "timing_s"}.
nlohmann::json LocatePointsJson(const LocatePointsSummary& summary);
// The table (or the JSON) on `out`; warnings and failures one line each on `err`.
void PrintLocatePointsReport(const LocatePointsSummary& summary, bool json, FILE* out,
                             FILE* err);

}  // namespace hoikit
