// What `hoikit eval motion` prints: J_e (mm), T_e (mm), R_e (degrees) per horizon and
// their means; the JSON form keeps SI units: {"joints", "mean": {J_e_m, T_e_m,
// R_e_rad}, "horizons": [{horizon, frames, J_e_m, T_e_m, R_e_rad}]}.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/eval_motion_stage.h"

namespace hoikit {

void PrintEvalMotion(const EvalMotionSummary& summary, FILE* out);
nlohmann::json EvalMotionJson(const EvalMotionSummary& summary);

}  // namespace hoikit
