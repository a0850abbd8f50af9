#include "hoikit/batch/local_batch.h"

#include <algorithm>
#include <atomic>
#include <thread>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/progress.h"

namespace hoikit {

void LocalBatchOptions::Check() const { HOIKIT_CHECK_OPTION(LocalBatchOptions, jobs, jobs >= 1); }

int ThreadsPerJob(int threads, int jobs) {
  const int cores = threads > 0 ? threads
                                : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, jobs));
}

std::vector<BatchSessionResult> RunLocalBatch(
    const std::vector<std::filesystem::path>& sessions, const BatchRun& run,
    const LocalBatchOptions& options,
    const std::function<void(const BatchSessionResult&)>& on_done) {
  options.Check();
  run.Check();
  std::vector<BatchSessionResult> results(sessions.size());
  Progress progress("sessions", sessions.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < sessions.size(); i = next++) {
      try {
        if (!options.force && SessionIsUpToDate(sessions[i], run)) {
          results[i] = SessionResultFromManifest(sessions[i], run);
          results[i].status = SessionStatus::kSkipped;
        } else {
          results[i] = RunSessionStages(sessions[i], run, 0, run.stages.size() - 1);
        }
      } catch (const Error& e) {  // e.g. a manifest or a log that cannot be written
        results[i] = FailedSession(sessions[i], e);
      }
      if (on_done) on_done(results[i]);
      progress.Tick();
    }
  };
  const int jobs = std::min<int>(options.jobs, std::max<std::size_t>(1, sessions.size()));
  std::vector<std::thread> workers;
  for (int j = 1; j < jobs; ++j) workers.emplace_back(worker);
  worker();
  for (std::thread& w : workers) w.join();
  return results;
}

}  // namespace hoikit
