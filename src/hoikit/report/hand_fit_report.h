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
// "mpvpe_mm", "pa_mpvpe_mm" (null otherwise); with an object "penetration_mm3",
// "max_penetration_mm3", "object_hand_frames", and with mesh truth "contact_vertices",
// "contact_fraction" (of the hand vertices within 2 mm of the surface in the truth, the
// fraction the fit keeps within 2 mm), "contact_fingertips" (fingertip vertices among
// them, over all hand-frames), "contact_fingertip_max_mm", "contact_fingertip_median_mm"
// (the fitted tips' distances to the surface), "contact_fingertip_fraction" (within
// 2 mm), "contact_fingertip_excess_max_mm" (fitted minus true distance); null without;
// "triangulation" (HandsTriangulateJson), "out", "meshes_written"}.
nlohmann::json HandsFitJson(const HandsFitSummary& summary);

// Frames fitted and speed, residuals per hand, errors against the truth, the file.
void PrintHandsFit(const HandsFitSummary& summary, FILE* out);

}  // namespace hoikit
