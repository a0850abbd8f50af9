// What `hoikit compare` prints (and `hoikit demo` reuses): a synthetic session's
// results, or a rig file, against the ground truth; per camera the intrinsics and pose
// errors beside the stages' own reprojection figures, and the track stage's poses
// against the true ones.
#pragma once

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "hoikit/pipeline/compare_stage.h"
#include "hoikit/pipeline/track_compare.h"

namespace hoikit {

// Per camera: ground-truth errors next to the calibration and locate figures.
void PrintCompare(const CompareSummary& summary, FILE* out);
// "cameras": {NAME: {fx_rel_err, fy_rel_err, cx_err_px, cy_err_px, dist_max_px,
// rot_err_deg, trans_err_mm, calib_rms_px, locate_reproj_mean_px, calib_detect_rms_px,
// calib_rms_ratio, marker_detect_rms_px}}, "reference" (when poses are relative to a
// camera), "unknown_cameras", "timing_s" (`timing`: stage -> wall seconds), and when
// the session was tracked the keys of TrackComparisonJson.
nlohmann::json CompareJson(const CompareSummary& summary,
                           const std::map<std::string, double>& timing);

// The track stage against the truth, max over the steps: per body the steps, rotation
// and translation errors, reprojection, and for the fingertips the errors over the
// steps seen by two or more cameras and the contact error. Nothing when the session
// has not been tracked.
void PrintTrackComparison(const TrackComparison& comparison, FILE* out);
// {"object": {...}, "fingertips": {NAME: {...}}}: errors (max, rms), per-step errors
// and 1-sigma figures; empty when the session has not been tracked.
nlohmann::json TrackComparisonJson(const TrackComparison& comparison);

// `hoikit compare`: the tables (or with `json` the JSON, without timing) on `out`.
void PrintCompareReport(const CompareSummary& summary, bool json, FILE* out);

}  // namespace hoikit
