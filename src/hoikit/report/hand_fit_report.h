// What `hoikit hands fit` prints: the JSON summary (for --json) and the text lines.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/hands_fit_stage.h"

namespace hoikit {

// {"hand_frames", "skipped_frames", "fit_seconds", "frames_per_s", "sides": [{"side",
// "model", "fitted", "skipped", "iterations", "shape", "reprojection_px",
// "keypoint3d_mm"}], with ground truth "evaluated_frames", "mpjpe_mm", "pa_mpjpe_mm",
// "triangulated_mpjpe_mm", "oracle_mpjpe_mm", "mpjpe_over_oracle", and with mesh truth
// "mpvpe_mm", "pa_mpvpe_mm" (null otherwise); "penetration_mm3" and "contact_fraction"
// are null (no object in a session yet); "triangulation" (HandsTriangulateJson),
// "out", "meshes_written"}.
nlohmann::json HandsFitJson(const HandsFitSummary& summary);

// Frames fitted and speed, residuals per hand, errors against the truth, the file.
void PrintHandsFit(const HandsFitSummary& summary, FILE* out);

}  // namespace hoikit
