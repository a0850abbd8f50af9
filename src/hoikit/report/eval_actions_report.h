// What `hoikit eval actions` prints: the samples, classes and each Top-k accuracy; and
// the JSON form {"samples", "classes", "top": {"1": {accuracy, correct}, ...}}.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/eval_actions_stage.h"

namespace hoikit {

void PrintEvalActions(const EvalActionsSummary& summary, FILE* out);
nlohmann::json EvalActionsJson(const EvalActionsSummary& summary);

}  // namespace hoikit
