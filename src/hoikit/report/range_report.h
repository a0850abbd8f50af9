// What `hoikit range`, `range calibrate` and `range eval` print.
//
// The stream's output, one JSON line per input frame (docs/ranging.md "Files"):
//   {"frame", "t", "model", "distance", "distance_raw", "distance_sigma" (hoikit, 1σ),
//    "palm_in_cam", "filter_lag_s",
//    "used_keypoints", "layout", "cursor", "state": "away|hover|pressed",
//    "events": ["hover_start", "press", "release", "hover_end"]}
// a frame without a distance has "distance": null, "reason" and "message" (e.g.
// "too_few_keypoints"), a frame without a hand "reason": "no_hand"; "snn" says when
// the paper models' SNN refused to extrapolate. Metres and seconds.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "hoikit/core/error.h"
#include "hoikit/pipeline/range_calibrate_stage.h"
#include "hoikit/pipeline/range_eval_stage.h"
#include "hoikit/pipeline/range_stream_stage.h"

namespace hoikit {

// One line of the stream (above); `model` names the ranging model.
nlohmann::json RangedFrameJson(const RangedFrame& frame, const std::string& model);
// "hoikit range: <error>; line skipped".
void PrintRangeSkippedLine(const Error& error, FILE* out);
// "hoikit range: N frames, R with a distance, S lines skipped".
void PrintRangeStream(const RangeStreamSummary& summary, FILE* out);

// {"out", "frames", "side", "sigma_m", "mu_m", "eta_m"} and, after a fit,
// "snn_degree" and "detector_bias": {"contraction_px", "std_error_px", "frames",
// "hands", "rejected"}.
nlohmann::json RangeCalibrateJson(const RangeCalibrateSummary& summary);
// The subject's triangle in mm, the SNN degree and detector contraction, the file.
void PrintRangeCalibrate(const RangeCalibrateSummary& summary, FILE* out);

// {"session", "test_frames", "models": {NAME: errors}, "limit": errors, "missing":
// {NAME: {reason: frames}}, "snn", "detector_bias", "fusion_rel_sigma"}; errors are
// {"mre", "frames", "coverage", "by_distance_cm", "by_condition",
// "by_joint_condition", "measured_cm" (models only)}.
nlohmann::json RangeEvalJson(const RangeEvalSummary& summary);
// The header, one table per model in the layout of seed 000's Tables 2-4 (mean
// measured distance per true distance and condition, MRE per row and column), the
// limit's MRE table, and the frames without a distance per model and reason.
void PrintRangeEval(const RangeEvalSummary& summary, FILE* out);

}  // namespace hoikit
