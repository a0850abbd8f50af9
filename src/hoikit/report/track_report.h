// What `hoikit track` prints (and `hoikit run` and `hoikit demo` reuse): steps tracked
// per body, the pose uncertainty, the reprojection tables in the layout of seed 004
// Tables 6.3-6.5 with the error-direction figures, the rigid-grasp deviations, what
// was skipped, the outputs and the timing; and as JSON the document of
// results/track_summary.json (io/tracking/track_summary_json.h).
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/track_stage.h"

namespace hoikit {

void PrintTrack(const TrackStageSummary& summary, FILE* out);
// The same document as results/track_summary.json.
nlohmann::json TrackJson(const TrackStageSummary& summary);

// `hoikit track`: the tables (or with `json` the JSON) on `out`; on `err` how many
// steps have no object pose, when there are any.
void PrintTrackReport(const TrackStageSummary& summary, bool json, FILE* out, FILE* err);

}  // namespace hoikit
