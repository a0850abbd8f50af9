// What `hoikit locate` prints (and `hoikit run` and `hoikit demo` reuse): the camera
// poses' reprojection table in the layout of seed 004 Table 6.2 and its JSON summary.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/locate_stage.h"

namespace hoikit {

// Per camera: Table 6.2 figures, marker counts, unknown ids, failures.
void PrintLocate(const LocateSummary& summary, FILE* out);
// "cameras": {NAME: {cam_from_box (4x4 row-major list), mean_px, median_px, std_px,
// rms_px, markers, distinct_markers, unknown_id_detections, unknown_ids,
// outlier_detections, other_body_detections, unreadable}}; "failed": {NAME:
// {error}}; "output"; "timing_s".
nlohmann::json LocateJson(const LocateSummary& summary);

// `hoikit locate`: the table (or with `json` the JSON) on `out`, one line per failed
// camera on `err`.
void PrintLocateReport(const LocateSummary& summary, bool json, FILE* out, FILE* err);

}  // namespace hoikit
