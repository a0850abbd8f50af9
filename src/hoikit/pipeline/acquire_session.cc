#include "hoikit/pipeline/acquire_session.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <ctime>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"
#include "hoikit/io/acquisition/forces_raw_csv.h"
#include "hoikit/io/base/png_file.h"
#include "hoikit/io/base/whole_file.h"
#include "hoikit/io/physics/forces_csv.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;

fs::path ManifestPath(const SessionLayout& layout) {
  return layout.CaptureDir() / "manifest.jsonl";
}

fs::path PartialStepDir(const SessionLayout& layout, int step) {
  return layout.CaptureDir() / ("." + StepName(step) + ".partial");
}

void CopyTree(const fs::path& from, const fs::path& to) {
  for (const fs::path& file : FilesBelow(from)) {
    WriteFileAtomic(to / file, ReadWholeFile(from / file));
  }
}

void RemoveAll(const fs::path& path) {
  std::error_code ec;
  fs::remove_all(path, ec);
  if (ec) ThrowIo("cannot remove: " + ec.message(), {path.string()});
}

// The temporary file core/atomic_file leaves when killed between creating and renaming
// it: the target's name + ".tmp" + the six characters mkstemp(3) chose.
bool IsAtomicWriteLeftover(const fs::path& file) {
  const std::string name = file.filename().string();
  constexpr std::size_t kTail = 10;  // ".tmpXXXXXX"
  if (name.size() <= kTail || name.compare(name.size() - kTail, 4, ".tmp") != 0) return false;
  return std::all_of(name.end() - 6, name.end(), [](unsigned char c) { return std::isalnum(c); });
}

}  // namespace

std::vector<fs::path> FilesBelow(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec)) files.push_back(it->path().lexically_relative(dir));
  }
  if (ec) ThrowIo("cannot list the folder: " + ec.message(), {dir.string()});
  std::sort(files.begin(), files.end());
  return files;
}

SessionFilesWriter CopySessionFiles(const fs::path& dir, bool with_truth) {
  return [dir, with_truth](const SessionLayout& layout, int) {
    const SessionLayout from(dir);
    SessionSpec spec = ReadSessionSpec(from.SessionYaml());
    CopyTree(from.MarkersDir(), layout.MarkersDir());
    if (with_truth) CopyTree(from.GroundTruth().dir, layout.GroundTruth().dir);
    spec.synthetic = spec.synthetic && with_truth;
    return spec;
  };
}

SessionSpec UpdateSessionYaml(const SessionLayout& layout, SessionSpec spec,
                       const std::function<void(SessionSpec&)>& update) {
  std::error_code ec;
  if (fs::exists(layout.SessionYaml(), ec)) {
    const SessionSpec existing = ReadSessionSpec(layout.SessionYaml());
    if (existing.cameras != spec.cameras) {
      ThrowUsage(fmt::format("{} was acquired with the cameras {}, not {}",
                             layout.SessionYaml().string(), fmt::join(existing.cameras, ","),
                             fmt::join(spec.cameras, ",")),
                 "use the same --cameras, or another --out");
    }
    spec.calib_views = existing.calib_views;
    spec.num_steps = existing.num_steps;
    spec.step_rotation_rad = existing.step_rotation_rad;
  }
  update(spec);
  WriteSessionSpec(layout.SessionYaml(), spec);
  return spec;
}

std::string UtcTimestamp() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                      now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%S", &utc);
  return fmt::format("{}.{:03d}Z", text, ms);
}

CaptureSession::CaptureSession(const SessionLayout& layout,
                               const CaptureManifestHeader& header, bool resume)
    : layout_(layout) {
  const fs::path path = ManifestPath(layout_);
  std::error_code ec;
  const bool has_manifest = fs::exists(path, ec);
  if (!resume) {
    if (has_manifest || !layout_.ListSteps().empty()) {
      ThrowUsage(fmt::format("{} already holds an acquisition", layout_.root.string()),
                 "continue it with --resume, or choose another --out");
    }
    manifest_.header = header;
  } else {
    if (!has_manifest) {
      ThrowUsage(fmt::format("nothing to resume: {} has no capture manifest", layout_.root.string()),
                 "start the acquisition without --resume");
    }
    manifest_ = ReadCaptureManifest(path);
    const CaptureManifestHeader& h = manifest_.header;
    auto differs = [&](const char* what, const std::string& was, const std::string& now) {
      if (was != now) {
        ThrowUsage(fmt::format("cannot resume: the acquisition in {} has {} {}, not {}",
                               layout_.root.string(), what, was, now),
                   "resume with the options it was started with");
      }
    };
    differs("--steps", std::to_string(h.steps), std::to_string(header.steps));
    differs("steps per revolution", std::to_string(h.steps_per_rev),
            std::to_string(header.steps_per_rev));
    differs("cameras", fmt::format("{}", fmt::join(h.cameras, ",")),
            fmt::format("{}", fmt::join(header.cameras, ",")));
    differs("sensors", fmt::format("{}", fmt::join(h.sensors, ",")),
            fmt::format("{}", fmt::join(header.sensors, ",")));
    differs("--fsr-samples", std::to_string(h.fsr_samples), std::to_string(header.fsr_samples));
    // What may change on resuming: the speed and the device's firmware.
    const std::vector<CaptureStepRecord> steps = std::move(manifest_.steps);
    manifest_.header = header;
    manifest_.steps = steps;
    for (fs::directory_iterator it(layout_.CaptureDir(), ec), end; !ec && it != end;
         it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (name.starts_with(".step_")) RemoveAll(it->path());
    }
    if (ec) ThrowIo("cannot list the folder: " + ec.message(), {layout_.CaptureDir().string()});
    for (const int step : layout_.ListSteps()) {
      if (!HasStep(step)) RemoveAll(layout_.StepDir(step));
    }
    for (const fs::path& file : FilesBelow(layout_.root)) {
      if (IsAtomicWriteLeftover(file)) RemoveAll(layout_.root / file);
    }
  }
  WriteCaptureManifest(path, manifest_);
  WriteForceFiles();
}

bool CaptureSession::HasStep(int step) const {
  return std::any_of(manifest_.steps.begin(), manifest_.steps.end(),
                     [step](const CaptureStepRecord& s) { return s.step == step; });
}

void CaptureSession::CommitStep(const CaptureStepRecord& record,
                                const std::vector<cv::Mat>& images, int png_compression) {
  const std::vector<std::string>& cameras = manifest_.header.cameras;
  const fs::path partial = PartialStepDir(layout_, record.step);
  RemoveAll(partial);
  ParallelFor(0, cameras.size(), [&](std::size_t c) {  // encoding dominates: ~35 ms at 1080p
    WritePng(partial / (cameras[c] + ".png"), images[c], png_compression);
  });
  const fs::path final_dir = layout_.StepDir(record.step);
  RemoveAll(final_dir);
  std::error_code ec;
  fs::rename(partial, final_dir, ec);
  if (ec) ThrowIo("cannot rename the step's folder: " + ec.message(), {final_dir.string()});
  CaptureManifest next = manifest_;
  next.steps.push_back(record);
  WriteCaptureManifest(ManifestPath(layout_), next);  // the step is complete
  manifest_ = std::move(next);
  WriteForceFiles();
}

void CaptureSession::WriteForceFiles() const {
  std::vector<CaptureStepRecord> steps = manifest_.steps;
  std::sort(steps.begin(), steps.end(),
            [](const CaptureStepRecord& a, const CaptureStepRecord& b) { return a.step < b.step; });
  ForceReadings forces;
  forces.fingers = manifest_.header.sensors;
  RawForceReadings raw;
  raw.sensors = manifest_.header.sensors;
  for (const CaptureStepRecord& s : steps) {
    forces.steps.push_back({s.step, s.rotation_rad, s.force_n});
    raw.steps.push_back({s.step, s.rotation_rad, manifest_.header.fsr_samples, s.raw});
  }
  WriteForcesCsv(layout_.Forces(), forces);
  WriteRawForcesCsv(layout_.CaptureDir() / "forces_raw.csv", raw);
}

}  // namespace hoikit
