// What `hoikit hands import | detect | triangulate` print: one JSON summary each (for
// --json) and the text lines, and the warnings logged about skipped input.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "hoikit/pipeline/hands_detect_stage.h"
#include "hoikit/pipeline/hands_import_stage.h"
#include "hoikit/pipeline/hands_triangulate_stage.h"

namespace hoikit {

// {"format", "camera", "frames", "hands", "skipped", "keypoints_outside_image",
//  "has_time", "out"}.
nlohmann::json HandsImportJson(const HandsImportSummary& summary);
// "N frames, H hands, S records skipped, K keypoints outside the image ... -> OUT".
void PrintHandsImport(const HandsImportSummary& summary, FILE* out);
// The warning about a record of `input` that was skipped: "INPUT:LINE: skipped: why"
// when it has a line.
void LogSkippedImportRecord(const LineIssue& issue, const std::string& input);

// One line, keys in this order: {"frames", "frames_with_hands", "hands", "unreadable",
// "palm_detector_runs", "landmark_runs", "model", "tracking", "ms_per_frame", "out"}.
nlohmann::ordered_json HandsDetectJson(const HandsDetectSummary& summary);
// "hands detect: N frames, ... ms per frame (MODEL model[, tracking])".
void PrintHandsDetect(const HandsDetectSummary& summary, FILE* out);
// The warning about an image that could not be decoded.
void LogUnreadableImage(const std::string& path);

// Counts, rates, per-camera noise and radius (pixels), the synchronisation
// ("sync_summary", report/sync_report.h) when made here, and with ground truth
// "mpjpe_mm", "oracle_mpjpe_mm", "mpjpe_over_oracle", "outlier_rejection",
// "false_rejection", "evaluated_points", "missing_with_truth", "gross_observations",
// "good_observations"; with --smooth a "smooth" object (HandsSmoothJson).
nlohmann::json HandsTriangulateJson(const HandsTriangulateSummary& summary);
// The smoothing: its options with units in the keys ("acceleration_sigma_m_s2",
// "bone_sigma_m", ...), its counts ("filled_points", "missing_points", "skipped_frames",
// ...), "frames_per_s", "edge_length_mm" per side, and with ground truth "mpjpe_mm",
// "oracle_mpjpe_mm", "mpjpe_over_oracle" (on the per-frame triangulated points),
// "per_frame_mpjpe_mm", "filled_mpjpe_mm", "edge_length_error_mm". Null without it.
nlohmann::json HandsSmoothJson(const HandsTriangulateSummary& summary);
// Points triangulated, valid views, speed, MPJPE with ground truth, the file written.
void PrintHandsTriangulate(const HandsTriangulateSummary& summary, FILE* out);
// The warning about a malformed keypoint line that was skipped.
void LogSkippedKeypointLine(const SkippedKeypointLine& line);

}  // namespace hoikit
