// The batch manifest of one session, SESSION/.hoikit_batch/manifest.json: what
// `hoikit batch` last ran on the session, how each stage ended, and the session's files
// after the last stage succeeded, so that a re-run skips a session whose files did not
// change (docs/batch.md). Local runs and Slurm array tasks write the same manifest; the
// batch reads its results from here, so it never depends on Slurm's accounting.
//
// Format (JSON, one object):
//   {"format": "hoikit-batch-manifest", "version": 1,
//    "key": "<stages> | <stage arguments> | hoikit <version>",
//    "stages": [{"stage": "track", "status": "ok" | "failed" | "running",
//                "exit_code": 0, "seconds": 1.25, "started": "2026-12-17T07:00:00Z",
//                "log": "track.log", "summary": {...the stage's --json...}}, ...],
//    "files": [{"path": "capture/step_000/left.png", "bytes": 123,
//               "mtime_ns": 1765955000000000000, "sha256": "<64 hex>"}, ...]}
// "files" is empty until every stage of "key" ended ok. Paths are relative to the
// session, with '/' separators, sorted; the manifest's own folder is not listed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hoikit {

// The folder below a session that holds the manifest and the stages' logs.
inline constexpr const char* kBatchFolder = ".hoikit_batch";

struct FileStamp {
  std::string path;  // relative to the session, '/'-separated
  std::uintmax_t bytes = 0;
  std::int64_t mtime_ns = 0;  // last modification, ns since the epoch
  std::string sha256;         // of the content, lowercase hex

  // Same content: path, size and digest (the modification time may differ).
  bool SameContent(const FileStamp& other) const {
    return path == other.path && bytes == other.bytes && sha256 == other.sha256;
  }
};

enum class StageStatus { kRunning, kOk, kFailed };
const char* StageStatusName(StageStatus status);

struct StageRecord {
  std::string stage;  // as named on the command line (batch/batch_stages.h)
  StageStatus status = StageStatus::kRunning;
  int exit_code = 0;
  double seconds = 0;   // wall time of the stage's process
  std::string started;  // UTC, ISO 8601
  std::string log;      // file name in the batch folder (stderr of the stage)
  nlohmann::json summary = nlohmann::json::object();  // the stage's --json output
};

struct BatchManifest {
  std::string key;
  std::vector<StageRecord> stages;
  std::vector<FileStamp> files;

  const StageRecord* Find(const std::string& stage) const;
  StageRecord& Upsert(const std::string& stage);  // the record of `stage`, added if new
};

std::filesystem::path BatchManifestPath(const std::filesystem::path& session);

// A missing manifest is an empty one (the session never ran in a batch). A malformed
// one is Error(kBadInput) naming the file and key.
BatchManifest ReadBatchManifest(const std::filesystem::path& path);
// Atomic (core/atomic_file.h); creates the batch folder.
void WriteBatchManifest(const std::filesystem::path& path, const BatchManifest& manifest);

}  // namespace hoikit
