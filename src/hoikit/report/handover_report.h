// What `hoikit handover` and `hoikit simulate handover` print: the stage's summary as
// text or JSON (with --json: state_accuracy, transition_latency_frames, gate_recall,
// gate_precision, frames_per_s, the object poses' accuracy and the bad input met).
#pragma once

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/handover_stage.h"
#include "hoikit/pipeline/simulate_handover_stage.h"

namespace hoikit {

nlohmann::json HandoverJson(const HandoverStageSummary& summary);
void PrintHandover(const HandoverStageSummary& summary, FILE* file);

nlohmann::json SimulateHandoverJson(const std::filesystem::path& out,
                                    const HandoverSimSessionSummary& summary);
void PrintSimulateHandover(const std::filesystem::path& out,
                           const HandoverSimSessionSummary& summary, FILE* file);

}  // namespace hoikit
