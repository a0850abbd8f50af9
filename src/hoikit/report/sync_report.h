// What `hoikit sync` prints, and the synchronisation part of `hoikit hands
// triangulate --json`: the JSON summary (times in seconds where the key ends in _s,
// milliseconds in _ms) and the per-camera table.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/sync_stage.h"

namespace hoikit {

// {"tolerance_s", "reference", "rows", "frame_period_s", "period_ambiguous",
//  "out_of_order", "max_mismatch_ms", "cameras": [{"camera", "offset_s", "from_event",
//  "frames", "matched", "dropped", "missing", "out_of_order", "max_mismatch_ms",
//  "mean_mismatch_ms", "offset_error_ms" (with truth)}], "truth" (with truth):
//  {"max_offset_error_ms", "max_offset_error_periods", "max_true_gap_ms",
//  "matched_pairs", "wrong_matches"}}.
nlohmann::json SyncJson(const SyncSummary& summary);

// Rows, reference, period and tolerance; one line per camera (offset, frames, matched,
// dropped, missing, mismatch); the truth's errors; the file written.
void PrintSync(const SyncSummary& summary, FILE* out);

// Warns (log) about frames out of timestamp order and offsets known only modulo the
// frame period.
void LogSyncWarnings(const SyncSummary& summary);

}  // namespace hoikit
