// What `hoikit touch` prints (docs/ranging.md "Live touch").
//
// One JSON line per frame: the range stream's line (range_report.h: "frame", "t",
// "model", "distance", "distance_sigma", "state", "events", ...) and
//   "latency_ms": grab → events known, "detect_ms": the detector on this frame,
//   "palm_detector": whether the palm detector ran (else the hand was tracked),
//   "image": the file, for an image folder.
// The summary (TouchSummaryJson, or a paragraph on stderr) has the frames, the latency's
// median and 95th percentile, and the per-frame cost of each stage, milliseconds.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/touch_stage.h"

namespace hoikit {

nlohmann::json TouchFrameJson(const TouchFrame& frame, const std::string& ranging_model);
nlohmann::json TouchSummaryJson(const TouchStageSummary& summary);
void PrintTouch(const TouchStageSummary& summary, FILE* out);

}  // namespace hoikit
