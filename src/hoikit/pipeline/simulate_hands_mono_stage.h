// hoikit simulate hands-mono as a stage: builds the monocular hand-ranging world of
// seed 000 (sim/hands_mono.h) and writes it as a hands-mono session folder
// (io/ranging/hands_mono_files.h, whose ReadHandsMonoDataset reads it back for
// `hoikit range eval`).
#pragma once

#include <cstddef>
#include <filesystem>

#include "hoikit/io/ranging/hands_mono_files.h"
#include "hoikit/sim/hands_mono.h"

namespace hoikit {

struct HandsMonoSessionOptions {
  HandsMonoOptions world;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct HandsMonoSessionSummary {
  std::size_t test_frames = 0;
  std::size_t fit_frames = 0;
  std::size_t subjects = 0;  // each with a calibration sequence
};

// Builds the world and writes it under `dir` (created if missing; files with the same
// names are replaced). Throws Error(kIo) naming the path when it cannot be written.
HandsMonoSessionSummary WriteHandsMonoSession(const std::filesystem::path& dir,
                                              const HandsMonoSessionOptions& options);

}  // namespace hoikit
