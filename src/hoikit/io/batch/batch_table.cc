#include "hoikit/io/batch/batch_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"

namespace hoikit {
namespace {

// The scalar leaves of `j` as (dotted key, CSV text).
void Flatten(const nlohmann::json& j, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>* out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix + "." + it.key();
    const nlohmann::json& v = it.value();
    if (v.is_object()) {
      Flatten(v, key, out);
    } else if (v.is_number_integer() || v.is_number_unsigned()) {
      out->emplace_back(key, v.dump());
    } else if (v.is_number_float()) {
      out->emplace_back(key, fmt::format("{:.10g}", v.get<double>()));
    } else if (v.is_boolean()) {
      out->emplace_back(key, v.get<bool>() ? "true" : "false");
    } else if (v.is_string()) {
      out->emplace_back(key, v.get<std::string>());
    }
  }
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

const char* SessionStatusName(SessionStatus status) {
  switch (status) {
    case SessionStatus::kOk: return "ok";
    case SessionStatus::kSkipped: return "skipped";
    case SessionStatus::kFailed: return "failed";
  }
  return "?";
}

double BatchSessionResult::Seconds() const {
  double total = 0;
  for (const StageRecord& r : stages) total += r.seconds;
  return total;
}

nlohmann::json BatchTableJson(const std::vector<BatchSessionResult>& results) {
  nlohmann::json sessions = nlohmann::json::array();
  std::map<std::string, int> counts = {{"ok", 0}, {"skipped", 0}, {"failed", 0}};
  for (const BatchSessionResult& r : results) {
    nlohmann::json stages = nlohmann::json::array();
    for (const StageRecord& s : r.stages) {
      stages.push_back({{"stage", s.stage},
                        {"status", StageStatusName(s.status)},
                        {"exit_code", s.exit_code},
                        {"seconds", s.seconds},
                        {"summary", s.summary}});
    }
    sessions.push_back({{"session", r.session},
                        {"status", SessionStatusName(r.status)},
                        {"failed_stage", r.failed_stage},
                        {"exit_code", r.exit_code},
                        {"seconds", r.Seconds()},
                        {"message", r.message},
                        {"stages", stages}});
    ++counts[SessionStatusName(r.status)];
  }
  return {{"sessions", sessions}, {"counts", counts}};
}

std::string BatchTableCsv(const std::vector<BatchSessionResult>& results) {
  std::vector<std::string> columns;
  std::vector<std::map<std::string, std::string>> rows;
  for (const BatchSessionResult& r : results) {
    std::vector<std::pair<std::string, std::string>> figures;
    for (const StageRecord& s : r.stages) Flatten(s.summary, s.stage, &figures);
    std::map<std::string, std::string> row;
    for (const auto& [key, value] : figures) {
      if (std::find(columns.begin(), columns.end(), key) == columns.end()) {
        columns.push_back(key);
      }
      row[key] = value;
    }
    rows.push_back(std::move(row));
  }
  std::string csv = "session,status,failed_stage,exit_code,seconds";
  for (const std::string& c : columns) csv += "," + CsvField(c);
  csv += "\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const BatchSessionResult& r = results[i];
    csv += fmt::format("{},{},{},{},{:.3f}", CsvField(r.session), SessionStatusName(r.status),
                       CsvField(r.failed_stage), r.exit_code, r.Seconds());
    for (const std::string& c : columns) {
      const auto v = rows[i].find(c);
      csv += "," + (v == rows[i].end() ? std::string() : CsvField(v->second));
    }
    csv += "\n";
  }
  return csv;
}

void WriteBatchTable(const std::filesystem::path& path,
                     const std::vector<BatchSessionResult>& results) {
  const std::string ext = path.extension().string();
  if (ext == ".csv") {
    WriteFileAtomic(path, BatchTableCsv(results));
  } else if (ext == ".json") {
    WriteFileAtomic(path, BatchTableJson(results).dump(1) + "\n");
  } else {
    ThrowUsage("--out " + path.string() + ": the summary table is .csv or .json");
  }
}

}  // namespace hoikit
