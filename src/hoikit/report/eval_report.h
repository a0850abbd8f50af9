// What `hoikit eval hand | object | fields` print: the JSON summaries (for --json),
// the text tables, and the failed frames and ignored estimates on stderr. Lengths in
// millimetres where the key or column says mm, angles in degrees.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "hoikit/pipeline/eval_fields_stage.h"
#include "hoikit/pipeline/eval_hand_stage.h"
#include "hoikit/pipeline/eval_object_stage.h"

namespace hoikit {

// {"format", "frames", "evaluated_frames", "failed_frame_count", "failed_frames",
//  "pa_alignment", "<metric>_mm" and "<metric>_auc" for mpjpe, rr_mpjpe, pa_mpjpe,
//  sc_tr_mpjpe (mpvpe, pa_mpvpe with vertices), "auc_range_mm", with vertices
//  "vertices_aligned_with" and "f_at_<T>mm[_unaligned]", with fps "fps",
//  "accel_error_mm_per_frame2", "accel_error_m_per_s2"}.
nlohmann::json EvalHandJson(const EvalHandSummary& summary);
// A header and one row per metric (value, AUC).
void PrintEvalHand(const EvalHandSummary& summary, FILE* out);
// The first ten failed frames, then their count when there are more.
void PrintEvalHandFailures(const EvalHandSummary& summary, FILE* out);

// The metrics over every instance, "failures" and "per_object": {ID: metrics}.
nlohmann::json EvalObjectJson(const EvalObjectSummary& summary);
// A header and one row per object, then "all".
void PrintEvalObject(const EvalObjectSummary& summary, FILE* out);
// The first ten failures, and the objects whose estimates were ignored.
void PrintEvalObjectWarnings(const EvalObjectSummary& summary, FILE* out);

// {"frames", "fps", "fields": {NAME: {"mean_distance_error_mm",
//  "accel_error_m_per_s2", "evaluated_frames", "failed_frames"}}}.
nlohmann::json EvalFieldsJson(const EvalFieldsSummary& summary);
// A header and one row per field (MDE in mm, acceleration error in m/s^2).
void PrintEvalFields(const EvalFieldsSummary& summary, FILE* out);
// The line about a failed frame of a field.
void PrintEvalFieldFailure(const std::string& field, int frame, FILE* out);

}  // namespace hoikit
