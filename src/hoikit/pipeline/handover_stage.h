// hoikit handover SESSION: seed 002's handover perception over a handover session's
// sequences (io/handover/handover_session.h): per frame the proximity gate with its
// reasons, the gated object's pose from its 9 keypoints with 1σ, the handover state
// and events (handover_processor.h), written as JSON lines
// (io/handover/results_jsonl.h); with ground truth in the session, the accuracy
// (handover_evaluation.h).
//
// Bad input never stops the run: a malformed detections line is reported (file, line,
// field) and skipped; a depth frame that is missing, of the wrong size or type, or
// unreadable is reported and the frame is processed without depth (the gate's depth
// cue is then unknown and the positions come from the known sizes); an object of a
// class the class table lacks is gated on its box but gets no pose, reported once per
// class.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/pipeline/handover_evaluation.h"
#include "hoikit/pipeline/handover_processor.h"

namespace hoikit {

struct HandoverStageOptions {
  HandoverProcessingOptions processing;
  // A depth folder replacing the session's: DIR/<sequence>/NNNNNN.png when that folder
  // exists, else DIR/NNNNNN.png. Empty: the session's.
  std::filesystem::path depth_dir;
  bool use_depth = true;              // false: run without depth
  std::filesystem::path objects_csv;  // empty: the session's objects.csv
  std::filesystem::path out_dir;      // empty: SESSION/handover
  bool zone_from_session = true;      // false: processing.states.zone as given

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct HandoverSequenceSummary {
  std::string name;
  int frames = 0;
  int skipped_lines = 0;
  int depth_ok = 0, depth_missing = 0, depth_bad = 0;
  int gated_frames = 0;
  int poses = 0;  // keypoint poses solved (ok or not)
  int poses_ok = 0;
  int ambiguous = 0;
  bool has_truth = false;
};

struct HandoverStageSummary {
  std::vector<HandoverSequenceSummary> sequences;
  int frames = 0;
  int skipped_lines = 0;
  int depth_ok = 0, depth_missing = 0, depth_bad = 0;
  int gated_frames = 0;      // the keypoint model ran (or would have) on these
  int keypoint_solves = 0;
  double keypoint_us = 0.0;  // mean time of one keypoint pose, microseconds
  std::vector<std::string> unknown_classes;
  std::vector<std::string> warnings;  // the first kMaxWarnings, one line each
  int warnings_total = 0;
  std::optional<HandoverAccuracy> accuracy;  // with ground truth
  double seconds = 0.0;       // the frame loop: reading, processing, formatting
  double frames_per_s = 0.0;
  std::filesystem::path out_dir;

  static constexpr int kMaxWarnings = 20;
  std::string BriefReport() const;
};

struct HandoverStageCallbacks {
  std::function<void(const std::string& warning)> on_warning;  // as they happen
  std::function<void(const HandoverFrameResult&)> on_frame;
};

// Throws hoikit::Error: kBadInput when the session's manifest, camera, class table or a
// sequence's detections are missing or malformed; kIo when they cannot be read.
HandoverStageSummary RunHandover(const std::filesystem::path& session,
                                 const HandoverStageOptions& options,
                                 const HandoverStageCallbacks& callbacks = {});

}  // namespace hoikit
