// Text output of the track stage, shared by `hoikit track` and `hoikit run`.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "hoikit/pipeline/locate_stage.h"
#include "hoikit/pipeline/track_compare.h"
#include "hoikit/pipeline/track_stage.h"

namespace hoikit::cli {

// Tables 6.3-6.5 layout, error-direction figures, rigid-grasp deviations, what was
// skipped, outputs and timing.
void PrintTrack(const TrackStageSummary& summary, FILE* out);

// `hoikit run`: the track stage after locate, when locate wrote a rig; an empty
// summary (steps_total 0) otherwise.
TrackStageSummary RunTrackAfterLocate(const std::string& session,
                                      const LocateSummary& locate);

// `hoikit compare` / `hoikit demo`: adds the "object" and "fingertips" keys of the
// track comparison to `json` (nothing when the session has not been tracked).
void AddTrackComparisonJson(const std::string& session, nlohmann::json* json);
// The same as text (nothing when the session has not been tracked).
void PrintTrackComparison(const std::string& session, FILE* out);

}  // namespace hoikit::cli
