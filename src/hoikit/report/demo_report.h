// What `hoikit demo` prints: after the simulated session, the calibrate and locate
// tables, one table per camera with seed 004's Tables 6.1 and 6.2 beside the
// ground-truth errors, then the track stage and its comparison with the truth; or as
// JSON the comparison (compare_report.h) with the stages' timing.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/demo_stage.h"

namespace hoikit {

// CompareJson of the comparison, "timing_s" = DemoSummary::Timing().
nlohmann::json DemoJson(const DemoSummary& summary);
void PrintDemo(const DemoSummary& summary, FILE* out);

// `hoikit demo`: the text (or with `json` the JSON) on `out`.
void PrintDemoReport(const DemoSummary& summary, bool json, FILE* out);

}  // namespace hoikit
