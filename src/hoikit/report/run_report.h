// What `hoikit run` prints: the reports of calibrate, locate and track in turn
// (calibrate_report.h, locate_report.h, track_report.h) and the total time.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/run_stage.h"

namespace hoikit {

// {"calibrate": CalibrateJson, "locate": LocateJson, "track": TrackJson (when the
// track ran), "timing_s": {"calibrate", "locate", "track", "total"}}.
nlohmann::json RunJson(const RunSummary& summary);
void PrintRun(const RunSummary& summary, FILE* out);

// `hoikit run`: the text (or with `json` the JSON) on `out`.
void PrintRunReport(const RunSummary& summary, bool json, FILE* out);

}  // namespace hoikit
