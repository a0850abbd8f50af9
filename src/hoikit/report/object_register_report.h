// What `hoikit object register` prints: the pose object_from_body and its 1 sigma (or
// why it is not determined), per marker the signed distance to the surface (less the
// marker radius), inside or outside, used or beyond alpha; the alternatives that fit
// as well (ambiguity); and the JSON form.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/object_register_stage.h"

namespace hoikit {

void PrintObjectRegister(const ObjectRegisterSummary& summary, FILE* out);
// {"object_from_body": 4x4 row-major, "determined", "undetermined_reason",
//  "rotation_sigma_deg", "translation_sigma_mm", "objective_m", "used_markers",
//  "markers": [{id, signed_distance_mm, inside, used}], "from_init", "starts",
//  "minima", "ambiguous", "alternatives": [{object_from_body, rotation_from_best_deg,
//  origin_from_best_mm, score_m2}], "score_m2", "output", "timing_s"}.
nlohmann::json ObjectRegisterJson(const ObjectRegisterSummary& summary);
// The table (or the JSON) on `out`; the ambiguity and an undetermined pose one line
// each on `err`.
void PrintObjectRegisterReport(const ObjectRegisterSummary& summary, bool json, FILE* out,
                               FILE* err);

}  // namespace hoikit
