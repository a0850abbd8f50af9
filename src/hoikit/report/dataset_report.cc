#include "hoikit/report/dataset_report.h"

#include <string>

#include "hoikit/report/report_values.h"

namespace hoikit {
namespace {

}  // namespace

nlohmann::json DatasetExportJson(const DatasetExportSummary& s) {
  nlohmann::json j;
  j["out"] = s.out.string();
  j["sessions"] = nlohmann::json::array();
  for (const DatasetSessionExport& e : s.sessions) {
    j["sessions"].push_back({{"name", e.name},
                             {"source", e.source.string()},
                             {"status", e.status},
                             {"samples", e.samples},
                             {"steps_without_pose", e.steps_without_pose},
                             {"images_missing", e.images_missing}});
  }
  j["sessions_total"] = s.sessions_total;
  j["samples_total"] = s.samples_total;
  j["files_copied"] = s.files_copied;
  j["files_kept"] = s.files_kept;
  j["bytes_copied"] = s.bytes_copied;
  j["seconds"] = s.seconds;
  return j;
}

void PrintDatasetExport(const DatasetExportSummary& s, FILE* out) {
  std::fprintf(out, "hoikit dataset export: %s\n", s.out.string().c_str());
  for (const DatasetSessionExport& e : s.sessions) {
    std::fprintf(out, "  %-16s %-9s %3d samples  from %s\n", e.name.c_str(),
                 e.status.c_str(), e.samples, e.source.string().c_str());
    if (!e.steps_without_pose.empty()) {
      std::fprintf(out, "    no object pose (no sample): steps %s\n",
                   StepList(e.steps_without_pose).c_str());
    }
    if (e.images_missing > 0) {
      std::fprintf(out, "    %d capture images missing (left out of their samples)\n",
                   e.images_missing);
    }
  }
  std::fprintf(out, "  files          %d copied (%.1f MB), %d unchanged\n",
               s.files_copied, s.bytes_copied / 1e6, s.files_kept);
  std::fprintf(
      out, "  export         %d samples of %d sessions (index.jsonl, manifest.json)\n",
      s.samples_total, s.sessions_total);
  std::fprintf(out, "  time           %.2f s\n", s.seconds);
}

nlohmann::json DatasetCheckJson(const DatasetCheckSummary& s) {
  return {{"dir", s.dir.string()}, {"ok", s.problems.empty()}, {"files", s.files},
          {"samples", s.samples},  {"sessions", s.sessions},   {"problems", s.problems},
          {"seconds", s.seconds}};
}

void PrintDatasetCheck(const DatasetCheckSummary& s, FILE* out) {
  std::fprintf(out, "hoikit dataset check: %s\n", s.dir.string().c_str());
  std::fprintf(out, "  %d files, %d samples of %d sessions: %s\n", s.files, s.samples,
               s.sessions, s.problems.empty() ? "every digest matches" : "PROBLEMS");
  for (const std::string& p : s.problems) std::fprintf(out, "  %s\n", p.c_str());
  std::fprintf(out, "  time           %.2f s\n", s.seconds);
}

}  // namespace hoikit
