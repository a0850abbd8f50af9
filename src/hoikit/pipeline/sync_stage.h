// The sync stage (`hoikit sync SESSION`, seed 003 B.2): the cameras' frame timestamps
// -> one row per reference frame with each camera's matched frame, and each camera's
// constant clock offset (sync/synchronise.h).
//
// Reads SESSION/timestamps/<camera>.csv (frame,timestamp; io/hands/sync_files.h), in
// the camera order of SESSION/rig.yaml when there is one (then by name), and the shared
// event SESSION/sync/events.csv (camera,t) when present. Writes sync/matches.csv and
// sync/offsets.csv. On a synthetic session (ground_truth/cameras.csv, written by
// `hoikit simulate hands-multiview`) the summary also holds the errors of the offsets
// and of the matches against the truth.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/sync/synchronise.h"

namespace hoikit {

struct SyncStageOptions {
  // tolerance, estimate_offsets; `reference` is replaced by the camera named below.
  SyncOptions sync;
  // The reference camera by name; empty: the first camera.
  std::string reference;
  // The shared-event CSV; empty: SESSION/sync/events.csv (used when it exists).
  std::filesystem::path events;
  // Output folder; empty: SESSION/sync.
  std::filesystem::path out;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

// A synchronisation against a synthetic session's truth. The true offset of camera c
// relative to the reference is offset_c - offset_ref of ground_truth/cameras.csv; a
// matched pair is a row's frame of a camera and of the reference, both known to the
// truth, and it is wrong when the two were captured at different true frames.
struct SyncTruthErrors {
  std::vector<double> offset_error_s;  // per stream: estimated - true offset, seconds
  double max_offset_error_s = 0.0;     // the largest |offset_error_s|
  double max_true_gap_s = 0.0;         // largest true time between a pair's frames
  long matched_pairs = 0;
  long wrong_matches = 0;
};

struct SyncSummary {
  SyncResult result;
  double tolerance_s = 0.0;  // SyncOptions::tolerance used
  std::optional<SyncTruthErrors> truth;
  // The files written; empty when the synchronisation was not written (another stage
  // synchronised on its own).
  std::filesystem::path matches_csv;
  std::filesystem::path offsets_csv;

  const std::string& ReferenceCamera() const;
  int NumOutOfOrder() const;    // over all streams
  double MaxMismatchS() const;  // largest matched |t_c - offset_c - t_ref|, seconds
  // One paragraph: cameras, rows, reference, period, tolerance, mismatch, offsets and
  // (with truth) their errors and the wrong matches.
  std::string BriefReport() const;
};

// Reads SESSION/timestamps/*.csv (in `camera_order`'s order, else by name) and, when
// `events_path` is not empty and exists, the shared event; synchronises to `reference`
// (a camera name, empty = the first). Writes nothing. Throws hoikit::Error (kBadInput)
// when there are no timestamp files or, with a non-empty `camera_order` (the rig's
// cameras), a file names a camera not in it; (kUsage) when `reference` has none
// (naming the cameras that have).
SyncResult SynchroniseSession(const std::filesystem::path& session,
                              const std::vector<std::string>& camera_order,
                              const std::string& reference, const SyncOptions& options,
                              const std::filesystem::path& events_path);

// The summary of `result`, with the truth's errors when SESSION has ground truth.
// Throws Error(kBadInput) naming ground_truth/cameras.csv when a synchronised camera is
// not in the truth (a timestamps file left from another session).
SyncSummary SummariseSync(SyncResult result, const std::filesystem::path& session,
                          double tolerance_s);

// `hoikit sync SESSION`: synchronises, writes matches.csv and offsets.csv, checks
// against the truth when there is one.
SyncSummary SyncSession(const std::filesystem::path& session,
                        const SyncStageOptions& options);

}  // namespace hoikit
