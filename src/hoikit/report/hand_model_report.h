// What `hoikit hand-model import | make-standin | info` print: one JSON object each
// (for --json) and the text lines.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/hand_model_stage.h"

namespace hoikit {

// {"path", "description", "side", "origin" ("mano" / "stand-in"), "licence",
//  "left_shapedirs_fixed", "vertices", "faces", "closed", "shape", "pca_components",
//  "tip_vertices", "extent_mm", "wrist_to_middle_tip_mm", "weights_sum_error",
//  "regressor_sum_error", "file_bytes"}.
nlohmann::ordered_json HandModelInfoJson(const HandModelInfo& info);
// A few lines: the description, sizes, tips, extent, closedness, the licence.
void PrintHandModelInfo(const HandModelInfo& info, FILE* out);

// {"input", "python", "script", "right_model", "left_shapedirs_reason", "seconds",
//  "model": HandModelInfoJson}.
nlohmann::ordered_json HandModelImportJson(const HandModelImportSummary& summary);
void PrintHandModelImport(const HandModelImportSummary& summary, FILE* out);

}  // namespace hoikit
