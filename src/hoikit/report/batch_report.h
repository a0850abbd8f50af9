// What `hoikit batch` prints: one line per session (status, time, the failed stage and
// why), the log tail of every failure, and the counts; or the JSON table
// (io/batch/batch_table.h) with --json.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "hoikit/io/batch/batch_table.h"

namespace hoikit {

// "ok      sessions/s01   run 3.2 s" — one finished session, for the log while a batch runs.
std::string BatchSessionLine(const BatchSessionResult& result);

void PrintBatchReport(const std::vector<BatchSessionResult>& results, bool json, FILE* out);

}  // namespace hoikit
