#include "hoikit/report/batch_report.h"

#include <fmt/format.h>

#include <algorithm>

namespace hoikit {

std::string BatchSessionLine(const BatchSessionResult& r) {
  std::string stages;
  for (const StageRecord& s : r.stages) stages += (stages.empty() ? "" : ",") + s.stage;
  std::string line = fmt::format("{:<8} {}  {}  {:.1f} s", SessionStatusName(r.status),
                                 r.session, stages.empty() ? "-" : stages, r.Seconds());
  if (r.status == SessionStatus::kFailed) {
    line += fmt::format("  [{}{}exit {}] {}", r.failed_stage, r.failed_stage.empty() ? "" : ": ",
                        r.exit_code, r.message);
  }
  return line;
}

void PrintBatchReport(const std::vector<BatchSessionResult>& results, bool json, FILE* out) {
  if (json) {
    std::fprintf(out, "%s\n", BatchTableJson(results).dump(1).c_str());
    return;
  }
  int ok = 0, skipped = 0, failed = 0;
  for (const BatchSessionResult& r : results) {
    std::fprintf(out, "%s\n", BatchSessionLine(r).c_str());
    ok += r.status == SessionStatus::kOk;
    skipped += r.status == SessionStatus::kSkipped;
    failed += r.status == SessionStatus::kFailed;
  }
  for (const BatchSessionResult& r : results) {
    if (r.status != SessionStatus::kFailed || r.log_tail.empty()) continue;
    std::fprintf(out, "\n%s, %s (log tail):\n", r.session.c_str(), r.failed_stage.c_str());
    std::fprintf(out, "%s", r.log_tail.c_str());
  }
  std::fprintf(out, "batch: %zu sessions: %d ok, %d skipped (up to date), %d failed\n",
               results.size(), ok, skipped, failed);
}

}  // namespace hoikit
