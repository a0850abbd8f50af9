// The summary table of a batch: one row per session with its status and every stage's
// key figures, as CSV (flat: one column per figure) and as JSON (nested: each stage's
// whole --json summary). `hoikit batch --out FILE.csv --out FILE.json` (docs/batch.md).
//
// CSV columns: session, status, failed_stage, exit_code, seconds, then
// "<stage>.<key>" for every number, string or boolean in a stage's summary (nested
// objects joined with '.', arrays left out: they are in the JSON), in the order first
// met; a figure a session lacks is empty. JSON: {"sessions": [{"session", "status",
// "failed_stage", "exit_code", "seconds", "message", "stages": [{"stage", "status",
// "exit_code", "seconds", "summary"}]}], "counts": {"ok", "failed", "skipped"}}.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hoikit/io/batch/batch_manifest.h"

namespace hoikit {

enum class SessionStatus { kOk, kSkipped, kFailed };
const char* SessionStatusName(SessionStatus status);

struct BatchSessionResult {
  std::string session;  // as given on the command line
  SessionStatus status = SessionStatus::kFailed;
  std::string failed_stage;  // the stage that failed, empty when none did
  int exit_code = 0;         // of the failed stage (or of the batch's own check)
  std::string message;       // why it failed: the last line of the stage's log
  std::string log_tail;      // the last lines of the failed stage's log
  std::vector<StageRecord> stages;  // as the session's manifest records them

  double Seconds() const;  // of the stages recorded
};

nlohmann::json BatchTableJson(const std::vector<BatchSessionResult>& results);
std::string BatchTableCsv(const std::vector<BatchSessionResult>& results);
// By the extension: .csv or .json (anything else is Error(kUsage)); atomic.
void WriteBatchTable(const std::filesystem::path& path,
                     const std::vector<BatchSessionResult>& results);

}  // namespace hoikit
