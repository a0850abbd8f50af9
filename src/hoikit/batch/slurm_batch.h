// A batch on a Slurm cluster: one job array per stage, task i of every array working
// on session i, each stage's array after the previous one's with aftercorr (a session's
// next stage starts as soon as its own previous stage ended ok; a failure stops only
// that session's chain). Each task runs `hoikit batch STAGES LIST --task-index $i
// --task-stage k`, which runs one stage on one session through batch/session_task.h, so
// the sessions' manifests and logs are those of a local batch. The cluster must see
// the sessions and the work folder at the same paths (a shared filesystem), and hoikit
// at the same path on every node (docs/batch.md).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "hoikit/batch/session_task.h"
#include "hoikit/batch/slurm_commands.h"

namespace hoikit {

struct SlurmBatchOptions {
  SlurmOptions slurm;
  std::filesystem::path work;  // the job scripts, the session list and Slurm's logs
  bool force = false;          // submit sessions that are up to date too
  bool wait = true;            // wait for the arrays to finish and collect the results
  std::vector<std::string> stage_arguments;  // after "--" in each task's command line
};

struct SlurmSubmission {
  std::vector<std::string> job_ids;          // one per stage, in stage order
  std::vector<std::filesystem::path> sessions;  // submitted (task i = sessions[i])
};

// Submits the sessions that are not up to date (all with force) and, with wait, polls
// squeue until no task is left, calling on_poll(queued tasks) after each poll. Returns
// every session's result in the order given (skipped, or from its manifest; without
// wait, the submitted ones as they stand). No sbatch on PATH, or a submission sbatch
// refuses, is Error(kIo) with sbatch's message; nothing is submitted after it.
std::vector<BatchSessionResult> RunSlurmBatch(
    const std::vector<std::filesystem::path>& sessions, const BatchRun& run,
    const SlurmBatchOptions& options, SlurmSubmission* submission = nullptr,
    const std::function<void(int)>& on_poll = {});

}  // namespace hoikit
