// The track stage's summary as JSON: what `hoikit track --json` prints and
// results/track_summary.json holds (lengths in mm and angles in degrees where the key
// says so, pixels elsewhere). Never NaN: absent values are absent keys.
#pragma once

#include <nlohmann/json.hpp>

#include "hoikit/pipeline/track_stage.h"

namespace hoikit {

nlohmann::json BodyErrorTableJson(const BodyErrorTable& table);
nlohmann::json TrackSummaryJson(const TrackStageSummary& summary);

}  // namespace hoikit
