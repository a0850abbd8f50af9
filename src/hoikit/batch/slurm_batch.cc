#include "hoikit/batch/slurm_batch.h"

#include <sys/stat.h>

#include <chrono>
#include <sstream>
#include <thread>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/core/subprocess.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

constexpr const char* kSlurmHint = "install Slurm's client commands (slurm-client) or "
                                   "give --sbatch/--squeue";

// The shell script of stage k's array: one session per task.
std::string TaskScript(const BatchRun& run, const SlurmBatchOptions& options,
                       const fs::path& list, std::size_t k) {
  std::string command = ShellQuote(run.hoikit.string()) + " batch " +
                        ShellQuote(JoinStageNames(run.stages)) + " " +
                        ShellQuote(list.string()) +
                        " --task-index \"$SLURM_ARRAY_TASK_ID\" --task-stage " +
                        std::to_string(k) + " --threads " +
                        std::to_string(options.slurm.cpus_per_task);
  if (!options.stage_arguments.empty()) {
    command += " --";
    for (const std::string& a : options.stage_arguments) command += " " + ShellQuote(a);
  }
  return "#!/bin/sh\n# hoikit batch: stage " + std::string(run.stages[k]->name) +
         " of " + JoinStageNames(run.stages) + ", task i = line i+1 of " + list.string() +
         "\nexec " + command + "\n";
}

std::string Submit(const SlurmOptions& slurm, const std::vector<std::string>& arguments) {
  const ProcessResult r = RunProcess(slurm.sbatch, arguments, kSlurmHint);
  if (r.exit_code != 0) {
    std::string why = r.standard_error.empty() ? r.standard_output : r.standard_error;
    while (!why.empty() && why.back() == '\n') why.pop_back();
    ThrowIo("sbatch refused the job array (exit " + std::to_string(r.exit_code) + "): " + why,
            {}, "see `sbatch --help`, and the cluster's partitions with `sinfo`");
  }
  const std::optional<std::string> id = ParseSbatchJobId(r.standard_output);
  if (!id) ThrowIo("sbatch answered \"" + r.standard_output + "\", not a job id");
  return *id;
}

// The number of tasks of `jobs` still queued or running.
int QueuedTasks(const SlurmOptions& slurm, const std::vector<std::string>& jobs) {
  const ProcessResult r = RunProcess(slurm.squeue, SqueueArguments(jobs), kSlurmHint);
  // squeue fails for job ids it has already forgotten (MinJobAge): none left.
  if (r.exit_code != 0) return 0;
  int tasks = 0;
  std::istringstream lines(r.standard_output);
  for (std::string line; std::getline(lines, line);) tasks += !line.empty();
  return tasks;
}

}  // namespace

std::vector<BatchSessionResult> RunSlurmBatch(const std::vector<fs::path>& sessions,
                                              const BatchRun& run,
                                              const SlurmBatchOptions& options,
                                              SlurmSubmission* submission,
                                              const std::function<void(int)>& on_poll) {
  run.Check();
  options.slurm.Check();
  std::vector<BatchSessionResult> results(sessions.size());
  std::vector<bool> submitted(sessions.size(), false);
  SlurmSubmission local;
  SlurmSubmission& sub = submission ? *submission : local;
  for (std::size_t i = 0; i < sessions.size(); ++i) {
    if (!fs::is_directory(sessions[i])) {
      results[i] = RunSessionStages(sessions[i], run, 0, 0);  // "not a session folder"
    } else if (!options.force && SessionIsUpToDate(sessions[i], run)) {
      results[i] = SessionResultFromManifest(sessions[i], run);
      results[i].status = SessionStatus::kSkipped;
    } else {
      submitted[i] = true;
      sub.sessions.push_back(fs::absolute(sessions[i]));
    }
  }
  if (!sub.sessions.empty()) {
    CreateOutputFolder(options.work / "logs");
    const fs::path list = fs::absolute(options.work / "sessions.txt");
    std::string text;
    for (const fs::path& s : sub.sessions) text += s.string() + "\n";
    WriteFileAtomic(list, text);
    // A fresh manifest per submitted session: a task that never starts (cancelled
    // after an earlier stage failed) then shows as "did not run", not as the last run.
    for (const fs::path& s : sub.sessions) {
      BatchManifest fresh;
      fresh.key = run.Key();
      WriteBatchManifest(BatchManifestPath(s), fresh);
    }
    std::optional<std::string> previous;
    for (std::size_t k = 0; k < run.stages.size(); ++k) {
      const std::string name(run.stages[k]->name);
      const fs::path script = fs::absolute(options.work / ("stage_" + std::to_string(k) + "_" +
                                                           name + ".sh"));
      WriteFileAtomic(script, TaskScript(run, options, list, k));
      ::chmod(script.c_str(), 0755);
      const std::string id = Submit(
          options.slurm,
          SbatchArguments(options.slurm, "hoikit-" + name, static_cast<int>(sub.sessions.size()),
                          script, fs::absolute(options.work / "logs" / (name + "_%a.out")),
                          previous));
      sub.job_ids.push_back(id);
      previous = id;
    }
    if (options.wait) {
      for (;;) {
        const int queued = QueuedTasks(options.slurm, sub.job_ids);
        if (on_poll) on_poll(queued);
        if (queued == 0) break;
        std::this_thread::sleep_for(std::chrono::duration<double>(options.slurm.poll_s));
      }
    }
  }
  for (std::size_t i = 0; i < sessions.size(); ++i) {
    if (!submitted[i]) continue;
    try {
      results[i] = SessionResultFromManifest(sessions[i], run);
    } catch (const Error& e) {
      results[i] = FailedSession(sessions[i], e);
    }
    results[i].session = sessions[i].string();
  }
  return results;
}

}  // namespace hoikit
