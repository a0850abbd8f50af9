// What `hoikit interaction-fields` prints: frames, vertices per mesh, per field the
// mean and smallest distance (mm), and the JSON form.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/interaction_fields_stage.h"

namespace hoikit {

void PrintInteractionFields(const InteractionFieldsSummary& summary, FILE* out);
// {"frames", "vertices": {r: N, ...}, "fields": {rt: {mean_m, min_m}, ...}, "output",
// "timing_s"}.
nlohmann::json InteractionFieldsJson(const InteractionFieldsSummary& summary);

}  // namespace hoikit
