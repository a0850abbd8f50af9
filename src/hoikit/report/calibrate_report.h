// What `hoikit calibrate` prints (and `hoikit run` and `hoikit demo` reuse): the
// calibration table in the layout of seed 004 Table 6.1, the shared-board rig of the
// --images mode, and their JSON summaries.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/calib/board_rig.h"
#include "hoikit/pipeline/calibrate_images_stage.h"
#include "hoikit/pipeline/calibrate_stage.h"

namespace hoikit {

// Per camera: views, Table 6.1 figures, intrinsics, coverage, warnings, and for a
// failed camera the reason and hint; for a camera a shared-board rig refined, a note
// that the figures are the rig's joint values and the camera's own calibration. Lists views where the board was not found and
// images that could not be read.
void PrintCalibrate(const CalibrateSummary& summary, FILE* out);
// "cameras": {NAME: {rms_px, fx, fy, cx, cy, dist, views_used, views_rejected,
// intrinsics: "joint" (a shared-board rig's, with "alone": {rms_px, fx, fy, cx, cy,
// dist} the camera's own) or "alone"}};
// "statistics": {NAME: Table 6.1 figures and coverage}; "failed": {NAME: {error,
// hint}}; "timing_s".
nlohmann::json CalibrateJson(const CalibrateSummary& summary);

// Shared-board rig: per camera cam_from_ref (rotation angle, centre), baseline, RMS.
void PrintBoardRig(const BoardRigSummary& rig, FILE* out);
// {NAME: {"cam_from_ref": 4x4 row-major list, "baseline_m"}} for connected cameras.
nlohmann::json BoardRigJson(const BoardRigSummary& rig);

// CalibrateJson, plus with several cameras "moments_matched_by" (image_pairing.h),
// "extrinsics" (BoardRigJson) or "extrinsics_failure" (why there is no rig), and
// "moments": per shared moment, worst first, {moment, used, cameras, worst_camera,
// rms_px, alone_rms_px, disagreement, other_camera, rotation_deg, translation_m}
// (calib/board_rig.h BoardRigMoment).
nlohmann::json CalibrateImagesJson(const CalibrateImagesSummary& summary);

// `hoikit calibrate SESSION`: the table (or with `json` the JSON) on `out`, one line
// per failed camera on `err`.
void PrintCalibrateReport(const CalibrateSummary& summary, bool json, FILE* out,
                          FILE* err);
// `hoikit calibrate --images`: the same, with the rig's table on `out` and on `err`
// how the views were paired, the moments and cameras the rig leaves out, or why there
// is no rig and where the intrinsics went instead.
void PrintCalibrateImagesReport(const CalibrateImagesSummary& summary, bool json,
                                FILE* out, FILE* err);

}  // namespace hoikit
