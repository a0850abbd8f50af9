// hoikit simulate handover as a stage: simulates the handover sequences of
// sim/handover_world.h and writes them as a handover session folder
// (io/handover/handover_session.h, docs/handover.md "Handover session"), which
// `hoikit handover` reads (pipeline/handover_stage.h).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/io/handover/truth_jsonl.h"
#include "hoikit/sim/handover_world.h"

namespace hoikit {

struct HandoverSimSessionOptions {
  HandoverWorldOptions world;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct HandoverSimSessionSummary {
  std::vector<std::string> sequences;
  std::vector<std::string> targets;  // the target class of each sequence
  int frames = 0;
  int depth_frames = 0;    // written
  int dropped_depth = 0;   // frames without a depth file
  std::size_t depth_bytes = 0;
  double seconds = 0.0;    // wall time
};

// A simulated frame's ground truth as the session's truth file holds it.
HandoverTruth TruthOfSimFrame(const HandoverSimFrame& frame);

// Writes the session under `dir` (created if missing; files with the same names are
// replaced). Throws Error(kIo) naming the path when it cannot be written.
HandoverSimSessionSummary WriteHandoverSimSession(const std::filesystem::path& dir,
                                                  const HandoverSimSessionOptions& options);

}  // namespace hoikit
