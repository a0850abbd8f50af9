#include "hoikit/pipeline/dataset_export_stage.h"

#include <fmt/format.h>

#include <chrono>
#include <map>
#include <set>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/whole_file.h"
#include "hoikit/io/dataset/dataset_index.h"
#include "hoikit/io/dataset/dataset_manifest.h"
#include "hoikit/io/dataset/file_sha256.h"
#include "hoikit/pipeline/dataset_samples.h"
#include "hoikit/pipeline/stage_clock.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;

constexpr const char* kIndex = "index.jsonl";
constexpr const char* kManifest = "manifest.json";

// The session's name in the export: its folder's name.
std::string SessionName(const fs::path& session) {
  fs::path p = session.lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  std::string name = p.filename().string();
  if (name.empty() || name == "." || name == "..") {
    name = fs::absolute(session).lexically_normal().filename().string();
  }
  return name;
}

// The files of `manifest` whose digest under `dir` differs, or that are missing.
std::vector<std::string> CheckFiles(const fs::path& dir,
                                    const DatasetManifest& manifest) {
  std::vector<std::string> problems;
  for (const auto& [name, digest] : manifest.files) {
    const fs::path path = dir / name;
    if (!fs::is_regular_file(path)) {
      problems.push_back(name + ": missing");
    } else if (Sha256OfFile(path).sha256 != digest.sha256) {
      problems.push_back(name + ": sha256 differs from the manifest's");
    }
  }
  return problems;
}

// An existing export's manifest and index, or empty ones for a new folder.
struct Existing {
  DatasetManifest manifest;
  std::vector<DatasetIndexLine> index;
};

Existing ReadExisting(const fs::path& dir) {
  Existing e;
  if (!fs::exists(dir)) return e;
  if (!fs::is_directory(dir)) ThrowBadInput("not a folder", {dir.string()});
  if (fs::is_empty(dir)) return e;
  if (!fs::exists(dir / kManifest)) {
    ThrowBadInput("neither empty nor a dataset export (no manifest.json)", {dir.string()},
                  "give an empty or new folder, or one that hoikit dataset export wrote");
  }
  e.manifest = ReadDatasetManifest(dir / kManifest);
  const std::vector<std::string> problems = CheckFiles(dir, e.manifest);
  if (!problems.empty()) {
    ThrowBadInput(
        fmt::format("the export differs from its manifest ({} file{}; first: {})",
                    problems.size(), problems.size() == 1 ? "" : "s", problems.front()),
        {(dir / kManifest).string()},
        "hoikit dataset check lists them; export into a new folder");
  }
  e.index = ReadDatasetIndex(dir / kIndex);
  return e;
}

}  // namespace

void DatasetExportOptions::Check() const {
  HOIKIT_CHECK_OPTION(DatasetExportOptions, out, !out.empty());
}

std::string DatasetExportSummary::BriefReport() const {
  int samples = 0;
  std::map<std::string, int> status;
  for (const DatasetSessionExport& s : sessions) {
    samples += s.samples;
    ++status[s.status];
  }
  std::string statuses;
  for (const auto& [name, count] : status) {
    statuses += fmt::format("{}{} {}", statuses.empty() ? "" : ", ", count, name);
  }
  return fmt::format(
      "Exported {} samples of {} session{} to {} ({}): {} files copied ({:.1f} MB), {} "
      "kept; the export holds {} samples of {} session{}.",
      samples, sessions.size(), sessions.size() == 1 ? "" : "s", out.string(), statuses,
      files_copied, bytes_copied / 1e6, files_kept, samples_total, sessions_total,
      sessions_total == 1 ? "" : "s");
}

DatasetExportSummary ExportDataset(const std::vector<fs::path>& sessions,
                                   const DatasetExportOptions& options) {
  options.Check();
  const auto start = std::chrono::steady_clock::now();
  if (sessions.empty()) ThrowUsage("no session to export");
  std::map<std::string, fs::path> names;
  for (const fs::path& session : sessions) {
    const std::string name = SessionName(session);
    if (!names.emplace(name, session).second) {
      ThrowBadInput(fmt::format("two sessions named '{}' ({} and {})", name,
                                names[name].string(), session.string()),
                    {session.string()}, "the export names a session by its folder");
    }
  }
  const fs::path& dir = options.out;
  Existing existing = ReadExisting(dir);
  // Read every session before writing anything, so bad input leaves DIR untouched.
  std::vector<SessionSamples> collected;
  for (const fs::path& session : sessions) {
    collected.push_back(
        CollectSessionSamples(session, SessionName(session), options.use_truth));
  }
  CreateOutputFolder(dir);

  DatasetExportSummary summary;
  summary.out = dir;
  DatasetManifest& manifest = existing.manifest;
  std::map<std::pair<std::string, int>, nlohmann::json> lines;
  for (const DatasetIndexLine& line : existing.index) {
    if (!names.contains(line.session)) lines[{line.session, line.step}] = line.value;
  }
  for (std::size_t i = 0; i < sessions.size(); ++i) {
    const std::string name = SessionName(sessions[i]);
    const SessionSamples& c = collected[i];
    DatasetSessionExport report;
    report.name = name;
    report.source = sessions[i];
    report.samples = static_cast<int>(c.samples.size());
    report.steps_without_pose = c.steps_without_pose;
    report.images_missing = c.images_missing;
    const bool known = manifest.sessions.contains(name);
    // The session's previous files go unless it still has them.
    std::set<std::string> wanted;
    for (const auto& file : c.files) wanted.insert(file.second);
    bool changed = !known;
    for (auto it = manifest.files.begin(); it != manifest.files.end();) {
      if (it->first.starts_with(name + "/") && !wanted.contains(it->first)) {
        fs::remove(dir / it->first);
        it = manifest.files.erase(it);
        changed = true;
      } else {
        ++it;
      }
    }
    for (const auto& [source, relative] : c.files) {
      const FileDigest digest = Sha256OfFile(source);
      const auto old = manifest.files.find(relative);
      if (old != manifest.files.end() && old->second.sha256 == digest.sha256) {
        ++summary.files_kept;
        continue;
      }
      WriteFileAtomic(dir / relative, ReadWholeFile(source));
      manifest.files[relative] = digest;
      ++summary.files_copied;
      summary.bytes_copied += static_cast<double>(digest.bytes);
      changed = true;
    }
    manifest.sessions[name] = {fs::absolute(sessions[i]).lexically_normal().string(),
                               report.samples};
    for (const DatasetSample& s : c.samples) {
      lines[{name, s.step}] = DatasetSampleJson(s);
    }
    report.status = !known ? "new" : changed ? "updated" : "unchanged";
    summary.sessions.push_back(report);
  }
  std::vector<nlohmann::json> index;
  for (auto& [key, line] : lines) index.push_back(std::move(line));
  WriteDatasetIndex(dir / kIndex, index);
  manifest.files[kIndex] = Sha256OfFile(dir / kIndex);
  manifest.samples = static_cast<int>(index.size());
  WriteDatasetManifest(dir / kManifest, manifest);
  summary.sessions_total = static_cast<int>(manifest.sessions.size());
  summary.samples_total = manifest.samples;
  summary.seconds = SecondsSince(start);
  return summary;
}

DatasetCheckSummary CheckDataset(const fs::path& dir) {
  const auto start = std::chrono::steady_clock::now();
  DatasetCheckSummary summary;
  summary.dir = dir;
  const DatasetManifest manifest = ReadDatasetManifest(dir / kManifest);
  summary.files = static_cast<int>(manifest.files.size());
  summary.sessions = static_cast<int>(manifest.sessions.size());
  summary.problems = CheckFiles(dir, manifest);
  if (fs::exists(dir / kIndex)) {
    summary.samples = static_cast<int>(ReadDatasetIndex(dir / kIndex).size());
    if (summary.samples != manifest.samples) {
      summary.problems.push_back(
          fmt::format("index.jsonl: {} samples, the manifest says {}", summary.samples,
                      manifest.samples));
    }
  }
  summary.seconds = SecondsSince(start);
  return summary;
}

}  // namespace hoikit
