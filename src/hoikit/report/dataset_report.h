// What `hoikit dataset export` and `hoikit dataset check` print, as text or JSON.
//
// export JSON: {"out", "sessions": [{"name", "source", "status" ("new", "updated",
//   "unchanged"), "samples", "steps_without_pose": [...], "images_missing"}],
//   "sessions_total", "samples_total", "files_copied", "files_kept", "bytes_copied",
//   "seconds"}
// check JSON: {"dir", "ok", "files", "samples", "sessions", "problems": [...],
//   "seconds"}
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "hoikit/pipeline/dataset_export_stage.h"

namespace hoikit {

nlohmann::json DatasetExportJson(const DatasetExportSummary& summary);
void PrintDatasetExport(const DatasetExportSummary& summary, FILE* out);

nlohmann::json DatasetCheckJson(const DatasetCheckSummary& summary);
void PrintDatasetCheck(const DatasetCheckSummary& summary, FILE* out);

}  // namespace hoikit
