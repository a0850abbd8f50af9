// What `hoikit eval grasp` prints: per sample contact (yes/no), Pen.V (mm^3), the
// penetration depth (mm), the contact area (mm^2) and collision (yes/no), then Con.R,
// mean Pen.V, Col.R and the means. The JSON form keeps SI units: {"samples",
// "pitch_m", "contact_distance_m", "Con_R", "Pen_V_m3", "Col_R", "depth_m",
// "contact_area_m2", "per_sample": [{name, contact, Pen_V_m3, depth_m,
// contact_area_m2, collision}]}.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/eval_grasp_stage.h"

namespace hoikit {

void PrintEvalGrasp(const EvalGraspSummary& summary, FILE* out);
nlohmann::json EvalGraspJson(const EvalGraspSummary& summary);

}  // namespace hoikit
