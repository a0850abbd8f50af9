#include "hoikit/batch/session_task.h"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/subprocess.h"
#include "hoikit/io/batch/session_files.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

std::string UtcNow() {
  return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}",
                     fmt::gmtime(std::chrono::system_clock::to_time_t(
                         std::chrono::system_clock::now())));
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The last `count` non-empty lines of `text`.
std::string Tail(const std::string& text, int count) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  std::string tail;
  for (std::size_t i = lines.size() > static_cast<std::size_t>(count) ? lines.size() - count : 0;
       i < lines.size(); ++i) {
    tail += lines[i] + "\n";
  }
  return tail;
}

void Fail(BatchSessionResult* result, const std::string& stage, int exit_code,
          const std::string& message, const std::string& log_tail = {}) {
  result->status = SessionStatus::kFailed;
  result->failed_stage = stage;
  result->exit_code = exit_code;
  result->message = message;
  result->log_tail = log_tail;
}

StageRecord RunStage(const fs::path& session, const BatchRun& run, const BatchStage& stage) {
  const fs::path folder = session / kBatchFolder;
  StageRecord record;
  record.stage = std::string(stage.name);
  record.started = UtcNow();
  record.log = record.stage + ".log";
  std::vector<std::string> arguments(stage.words.begin(), stage.words.end());
  arguments.insert(arguments.end(),
                   {session.string(), "--json", "--threads", std::to_string(run.threads)});
  arguments.insert(arguments.end(), run.arguments.begin(), run.arguments.end());
  const fs::path json = folder / (record.stage + ".json");
  const auto start = std::chrono::steady_clock::now();
  const ProcessResult process =
      RunProcessToFiles(run.hoikit, arguments, json, folder / record.log, "");
  record.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  record.exit_code = process.exit_code;
  record.status = process.exit_code == 0 ? StageStatus::kOk : StageStatus::kFailed;
  // The stage's JSON summary; a stage that failed before printing one leaves {}.
  const nlohmann::json summary = nlohmann::json::parse(ReadText(json), nullptr, false);
  if (summary.is_object()) record.summary = summary;
  return record;
}

}  // namespace

void BatchRun::Check() const {
  HOIKIT_CHECK_OPTION(BatchRun, threads, threads >= 1);
  if (stages.empty()) ThrowUsage("a batch needs at least one stage");
}

std::string BatchRun::Key() const {
  std::string args;
  for (const std::string& a : arguments) args += (args.empty() ? "" : " ") + a;
  return JoinStageNames(stages) + " | " + args + " | hoikit " + version;
}

BatchSessionResult FailedSession(const fs::path& session, const Error& error) {
  BatchSessionResult result;
  result.session = session.string();
  Fail(&result, "", error.exit_code(), error.what());
  return result;
}

bool SessionIsUpToDate(const fs::path& session, const BatchRun& run) {
  if (!fs::is_directory(session)) return false;
  const BatchManifest manifest = ReadBatchManifest(BatchManifestPath(session));
  if (manifest.key != run.Key() || manifest.files.empty()) return false;
  for (const BatchStage* stage : run.stages) {
    const StageRecord* r = manifest.Find(std::string(stage->name));
    if (r == nullptr || r->status != StageStatus::kOk) return false;
  }
  return SameFiles(StampSessionFiles(session, manifest.files), manifest.files);
}

BatchSessionResult SessionResultFromManifest(const fs::path& session, const BatchRun& run,
                                             std::size_t through) {
  BatchSessionResult result;
  result.session = session.string();
  result.status = SessionStatus::kOk;
  if (!fs::is_directory(session)) {
    Fail(&result, "", 3, session.string() + " is not a folder");
    return result;
  }
  const BatchManifest manifest = ReadBatchManifest(BatchManifestPath(session));
  for (std::size_t k = 0; k < run.stages.size() && k <= through; ++k) {
    const BatchStage* stage = run.stages[k];
    const StageRecord* r =
        manifest.key == run.Key() ? manifest.Find(std::string(stage->name)) : nullptr;
    if (r == nullptr) {
      Fail(&result, std::string(stage->name), 1, "did not run (a task that never started?)");
      break;
    }
    result.stages.push_back(*r);
    if (r->status != StageStatus::kOk) {
      const std::string log = ReadText(session / kBatchFolder / r->log);
      Fail(&result, r->stage, r->status == StageStatus::kRunning ? 1 : r->exit_code,
           r->status == StageStatus::kRunning ? "did not finish (killed?)" : Tail(log, 1),
           Tail(log, 8));
      if (!result.message.empty() && result.message.back() == '\n') result.message.pop_back();
      break;
    }
  }
  return result;
}

BatchSessionResult RunSessionStages(const fs::path& session, const BatchRun& run,
                                    std::size_t first, std::size_t last) {
  run.Check();
  BatchSessionResult result;
  result.session = session.string();
  if (!fs::is_directory(session)) {
    Fail(&result, first < run.stages.size() ? std::string(run.stages[first]->name) : "", 3,
         session.string() + " is not a session folder (no such folder)");
    return result;
  }
  const fs::path manifest_path = BatchManifestPath(session);
  BatchManifest manifest;
  if (first > 0) {
    manifest = ReadBatchManifest(manifest_path);
    const StageRecord* before =
        manifest.key == run.Key() ? manifest.Find(std::string(run.stages[first - 1]->name))
                                  : nullptr;
    if (before == nullptr || before->status != StageStatus::kOk) {
      StageRecord& r = manifest.Upsert(std::string(run.stages[first]->name));
      r.status = StageStatus::kFailed;
      r.exit_code = 3;
      WriteBatchManifest(manifest_path, manifest);
      return SessionResultFromManifest(session, run, first);
    }
  }
  manifest.key = run.Key();
  manifest.files.clear();
  for (std::size_t k = first; k <= last && k < run.stages.size(); ++k) {
    const std::string name(run.stages[k]->name);
    StageRecord& started = manifest.Upsert(name);
    started = StageRecord{};
    started.stage = name;
    started.started = UtcNow();
    started.log = name + ".log";
    WriteBatchManifest(manifest_path, manifest);
    const StageRecord done = RunStage(session, run, *run.stages[k]);
    manifest.Upsert(name) = done;
    if (done.status != StageStatus::kOk) break;
    if (k + 1 == run.stages.size()) manifest.files = StampSessionFiles(session);
  }
  WriteBatchManifest(manifest_path, manifest);
  return SessionResultFromManifest(session, run, last);
}

}  // namespace hoikit
