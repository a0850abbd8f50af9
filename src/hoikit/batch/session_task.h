// One session's share of a batch: whether it needs running, and running stages on it
// one hoikit process each, with the session's batch manifest (io/batch/batch_manifest.h)
// written as each stage starts and ends. Local batches and Slurm array tasks both run
// sessions through here, so both leave the same manifest and logs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/batch/batch_stages.h"
#include "hoikit/core/error.h"
#include "hoikit/io/batch/batch_table.h"

namespace hoikit {

// What every session of a batch runs.
struct BatchRun {
  std::filesystem::path hoikit;        // the hoikit executable the stages run with
  std::string version;                 // its version (part of the key)
  std::vector<const BatchStage*> stages;
  std::vector<std::string> arguments;  // given to every stage, after `SESSION --json`
  int threads = 1;                     // --threads of each stage's process (>= 1)

  void Check() const;
  // "calibrate,locate | --pad 0.002 | hoikit 0.9.0": a manifest made with another
  // key is out of date.
  std::string Key() const;
};

// True when `session`'s manifest has run.Key(), every stage ended ok, and the
// session's files have the content recorded after its last stage (a changed, added
// or removed file makes it false).
bool SessionIsUpToDate(const std::filesystem::path& session, const BatchRun& run);

// Runs stages [first, last] of `run` on `session`, in order, each as
// `hoikit <words> SESSION --json --threads N <arguments>` with stdout in
// .hoikit_batch/<stage>.json and stderr in .hoikit_batch/<stage>.log; stops at the
// first stage that exits non-zero. first == 0 starts a fresh manifest; a later first
// needs stage first-1 recorded ok under the same key (else that stage is recorded as
// failed, exit 3). When the last stage of the run ends ok, the session's files are
// recorded. A session that is not a folder fails with exit 3 and runs nothing.
BatchSessionResult RunSessionStages(const std::filesystem::path& session, const BatchRun& run,
                                    std::size_t first, std::size_t last);

// The result recorded in `session`'s manifest for the run's stages [0, through] (all
// by default; for a batch that ran elsewhere, as Slurm's tasks do): failed at the first
// stage not recorded ok.
BatchSessionResult SessionResultFromManifest(const std::filesystem::path& session,
                                             const BatchRun& run,
                                             std::size_t through = SIZE_MAX);

// A session the batch could not handle at all (its manifest unreadable, a log that
// cannot be written): failed with the error's exit code and message.
BatchSessionResult FailedSession(const std::filesystem::path& session, const Error& error);

}  // namespace hoikit
