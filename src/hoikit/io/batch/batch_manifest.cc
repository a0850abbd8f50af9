#include "hoikit/io/batch/batch_manifest.h"

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/json_value.h"
#include "hoikit/io/base/whole_file.h"

namespace hoikit {
namespace {

constexpr const char* kBatchFormat = "hoikit-batch-manifest";

StageStatus ParseStatus(const std::string& name, const ErrorLocation& where) {
  for (const StageStatus s : {StageStatus::kRunning, StageStatus::kOk, StageStatus::kFailed}) {
    if (name == StageStatusName(s)) return s;
  }
  ThrowBadInput("unknown status \"" + name + "\"", where, "running, ok or failed");
}

StageRecord ParseStage(const nlohmann::json& j, const ErrorLocation& where) {
  StageRecord r;
  r.stage = JsonString(JsonMember(j, "stage", where), JsonKey(where, "stage"));
  r.status = ParseStatus(JsonString(JsonMember(j, "status", where), JsonKey(where, "status")),
                         JsonKey(where, "status"));
  r.exit_code = static_cast<int>(
      JsonInteger(JsonMember(j, "exit_code", where), JsonKey(where, "exit_code"), 0, 255));
  r.seconds = JsonDouble(JsonMember(j, "seconds", where), JsonKey(where, "seconds"));
  r.started = JsonString(JsonMember(j, "started", where), JsonKey(where, "started"));
  r.log = JsonString(JsonMember(j, "log", where), JsonKey(where, "log"));
  r.summary = JsonObject(JsonMember(j, "summary", where), JsonKey(where, "summary"));
  return r;
}

FileStamp ParseFile(const nlohmann::json& j, const ErrorLocation& where) {
  FileStamp f;
  f.path = JsonString(JsonMember(j, "path", where), JsonKey(where, "path"));
  f.bytes = static_cast<std::uintmax_t>(
      JsonInteger(JsonMember(j, "bytes", where), JsonKey(where, "bytes"), 0, INT64_MAX));
  f.mtime_ns = JsonInteger(JsonMember(j, "mtime_ns", where), JsonKey(where, "mtime_ns"),
                           INT64_MIN, INT64_MAX);
  f.sha256 = JsonString(JsonMember(j, "sha256", where), JsonKey(where, "sha256"));
  return f;
}

}  // namespace

const char* StageStatusName(StageStatus status) {
  switch (status) {
    case StageStatus::kRunning: return "running";
    case StageStatus::kOk: return "ok";
    case StageStatus::kFailed: return "failed";
  }
  return "?";
}

const StageRecord* BatchManifest::Find(const std::string& stage) const {
  for (const StageRecord& r : stages) {
    if (r.stage == stage) return &r;
  }
  return nullptr;
}

StageRecord& BatchManifest::Upsert(const std::string& stage) {
  for (StageRecord& r : stages) {
    if (r.stage == stage) return r;
  }
  stages.push_back({});
  stages.back().stage = stage;
  return stages.back();
}

std::filesystem::path BatchManifestPath(const std::filesystem::path& session) {
  return session / kBatchFolder / "manifest.json";
}

BatchManifest ReadBatchManifest(const std::filesystem::path& path) {
  BatchManifest manifest;
  if (!std::filesystem::exists(path)) return manifest;
  const ErrorLocation where{path.string(), 0, ""};
  const nlohmann::json j = JsonObject(ParseJsonText(ReadWholeFile(path), where), where);
  if (JsonString(JsonMember(j, "format", where), JsonKey(where, "format")) != kBatchFormat) {
    ThrowBadInput("not a hoikit batch manifest", JsonKey(where, "format"));
  }
  manifest.key = JsonString(JsonMember(j, "key", where), JsonKey(where, "key"));
  const ErrorLocation stages_at = JsonKey(where, "stages");
  const nlohmann::json& stages = JsonArray(JsonMember(j, "stages", where), stages_at);
  for (std::size_t i = 0; i < stages.size(); ++i) {
    manifest.stages.push_back(ParseStage(stages[i], JsonIndex(stages_at, i)));
  }
  const ErrorLocation files_at = JsonKey(where, "files");
  const nlohmann::json& files = JsonArray(JsonMember(j, "files", where), files_at);
  for (std::size_t i = 0; i < files.size(); ++i) {
    manifest.files.push_back(ParseFile(files[i], JsonIndex(files_at, i)));
  }
  return manifest;
}

void WriteBatchManifest(const std::filesystem::path& path, const BatchManifest& manifest) {
  nlohmann::json stages = nlohmann::json::array();
  for (const StageRecord& r : manifest.stages) {
    stages.push_back({{"stage", r.stage},
                      {"status", StageStatusName(r.status)},
                      {"exit_code", r.exit_code},
                      {"seconds", r.seconds},
                      {"started", r.started},
                      {"log", r.log},
                      {"summary", r.summary}});
  }
  nlohmann::json files = nlohmann::json::array();
  for (const FileStamp& f : manifest.files) {
    files.push_back(
        {{"path", f.path}, {"bytes", f.bytes}, {"mtime_ns", f.mtime_ns}, {"sha256", f.sha256}});
  }
  const nlohmann::json j = {{"format", kBatchFormat}, {"version", 1},     {"key", manifest.key},
                            {"stages", stages},  {"files", files}};
  CreateOutputFolder(path.parent_path());
  WriteFileAtomic(path, j.dump(1) + "\n");
}

}  // namespace hoikit
