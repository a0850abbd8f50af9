// A batch on this machine: sessions in parallel, each a chain of stage processes
// (batch/session_task.h), with a progress bar over sessions. Parallelism is across
// sessions (jobs) and inside each stage (threads); jobs × threads stays within the
// cores, so the machine is not oversubscribed.
//
// Measured (bench/batch_bench.cc, 4 small box sessions, `hoikit run`, 2 cores): see
// docs/batch.md for the jobs/threads trade-off.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include "hoikit/batch/session_task.h"

namespace hoikit {

struct LocalBatchOptions {
  int jobs = 1;        // sessions at once (>= 1)
  bool force = false;  // run sessions that are up to date too

  void Check() const;
};

// Every session in the order given: skipped when up to date (unless force), else its
// stages run; a session that fails does not stop the others. `on_done` (optional) is
// called after each session, from the worker that ran it.
std::vector<BatchSessionResult> RunLocalBatch(
    const std::vector<std::filesystem::path>& sessions, const BatchRun& run,
    const LocalBatchOptions& options,
    const std::function<void(const BatchSessionResult&)>& on_done = {});

// The thread count for each of `jobs` processes out of `threads` (0 = all cores).
int ThreadsPerJob(int threads, int jobs);

}  // namespace hoikit
