// What calibrate, locate, compare, run and demo print: human-readable tables (seed 004
// Tables 6.1 and 6.2, side by side with ground-truth errors) and the JSON summaries
// whose keys issue 3 names.
#pragma once

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "hoikit/calib/board_rig.h"
#include "hoikit/pipeline/calibrate_stage.h"
#include "hoikit/pipeline/compare_stage.h"
#include "hoikit/pipeline/locate_stage.h"

namespace hoikit::cli {

using Timing = std::map<std::string, double>;  // stage -> wall seconds

// Per camera: views, Table 6.1 figures, intrinsics, coverage, warnings, and for a
// failed camera the reason and hint. Lists views where the board was not found and
// images that could not be read.
void PrintCalibrate(const CalibrateSummary& summary, FILE* out);
// "cameras": {NAME: {rms_px, fx, fy, cx, cy, dist, views_used, views_rejected}};
// "statistics": {NAME: Table 6.1 figures and coverage}; "failed": {NAME: {error,
// hint}}; "timing_s".
nlohmann::json CalibrateJson(const CalibrateSummary& summary);

// Shared-board rig: per camera cam_from_ref (rotation angle, centre), baseline, RMS.
void PrintBoardRig(const BoardRigSummary& rig, FILE* out);
// {NAME: {"cam_from_ref": 4x4 row-major list, "baseline_m"}} for connected cameras.
nlohmann::json BoardRigJson(const BoardRigSummary& rig);

// Per camera: Table 6.2 figures, marker counts, unknown ids, failures.
void PrintLocate(const LocateSummary& summary, FILE* out);
nlohmann::json LocateJson(const LocateSummary& summary);

// Per camera: ground-truth errors next to the calibration and locate figures.
void PrintCompare(const CompareSummary& summary, FILE* out);
// "cameras": {NAME: {fx_rel_err, fy_rel_err, cx_err_px, cy_err_px, dist_max_px,
// rot_err_deg, trans_err_mm, calib_rms_px, locate_reproj_mean_px, calib_detect_rms_px,
// calib_rms_ratio, marker_detect_rms_px}}, "reference" (when poses are relative to a
// camera), "timing_s".
nlohmann::json CompareJson(const CompareSummary& summary, const Timing& timing);
// calib_rms_px / calib_detect_rms_px (about 1 at the noise floor), NaN when unknown.
double CalibRmsRatio(const CameraComparison& c);

// Parses repeated --model values: "fisheye" (every camera) or "left=fisheye".
// Throws Error(kUsage) on an unknown model name.
void ParseModelOptions(const std::vector<std::string>& values, CalibrateOptions* options);

}  // namespace hoikit::cli
