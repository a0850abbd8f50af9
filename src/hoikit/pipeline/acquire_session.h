// The session folder an acquisition writes (io/session/session.h's layout, plus
// capture/manifest.jsonl and capture/forces_raw.csv; docs/acquisition.md), written so
// that nothing is lost: each step's images go to capture/.step_NNN.partial/ and the
// folder is renamed to capture/step_NNN/ once all are written; then the manifest
// (io/acquisition/capture_manifest.h) is rewritten with the step, atomically — the
// step is complete from that moment — and forces.csv and forces_raw.csv are rewritten
// from the manifest. A crash at any point leaves a session whose manifest lists only
// complete steps; on resuming, partial folders and step folders the manifest does not
// list are removed, so are the temporary files of atomic writes that were killed
// (core/atomic_file.h), and forces.csv is written again from the manifest.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include "hoikit/acquire/camera_source.h"
#include "hoikit/io/acquisition/capture_manifest.h"
#include "hoikit/io/session/session.h"

namespace hoikit {

// What the session's fixed part comes from: the virtual box (its markers and ground
// truth, pipeline/acquire_sim_cameras.h), or a template session folder (its
// session.yaml and markers/). `write` writes markers/ (and ground_truth/) into the
// session and returns its session.yaml; calib_views > 0 when calibration views are
// being captured.
using SessionFilesWriter =
    std::function<SessionSpec(const SessionLayout& layout, int calib_views)>;

// A writer copying `dir`/session.yaml's description and markers/*.csv (and, when
// `with_truth`, ground_truth/, for a replay of a synthetic session). Throws
// Error(kBadInput) naming dir/session.yaml when it is missing or invalid.
SessionFilesWriter CopySessionFiles(const std::filesystem::path& dir, bool with_truth);

// Writes session.yaml: `spec` from the writer, merged with the session.yaml already in
// the folder (an earlier `acquire calib` or `acquire auto`), whose calib_views and
// num_steps are kept unless `update` changes them; returns what it wrote. Throws
// Error(kUsage) when the folder's session.yaml lists other cameras.
SessionSpec UpdateSessionYaml(const SessionLayout& layout, SessionSpec spec,
                       const std::function<void(SessionSpec&)>& update);

// The regular files below `dir`, relative to it, sorted; empty when `dir` does not
// exist. Throws Error(kIo) naming the folder when it cannot be read.
std::vector<std::filesystem::path> FilesBelow(const std::filesystem::path& dir);

// "2025-03-01T10:15:02.125Z": now, UTC.
std::string UtcTimestamp();

class CaptureSession {
 public:
  // A new acquisition (resume false): refuses (Error(kUsage)) a session that already
  // holds a manifest or capture steps. resume true: reads the manifest (Error(kUsage)
  // when there is none, or its steps, steps per revolution, cameras or sensors differ
  // from `header`'s), removes partial and unlisted step folders and the temporary files
  // of killed atomic writes anywhere in the session, writes the force files
  // from it. Writes the manifest's header either way.
  CaptureSession(const SessionLayout& layout, const CaptureManifestHeader& header,
                 bool resume);

  const CaptureManifest& manifest() const { return manifest_; }
  bool HasStep(int step) const;
  // Writes the step's images (PNG, zlib level `png_compression`), the manifest with
  // `record` added and the force files. `images` in the order of the header's cameras.
  // Throws Error(kIo) naming the path that cannot be written; the step is then not
  // in the manifest.
  void CommitStep(const CaptureStepRecord& record, const std::vector<cv::Mat>& images,
                  int png_compression);

 private:
  void WriteForceFiles() const;

  SessionLayout layout_;
  CaptureManifest manifest_;
};

}  // namespace hoikit
