// What hoikit says to Slurm and reads back: the sbatch command line of one stage's job
// array, its --parsable answer, and squeue's list of the jobs still queued or
// running. Only the client commands (sbatch, squeue) are used, never accounting
// (sacct): a batch's results are in the sessions' manifests (io/batch).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hoikit {

struct SlurmOptions {
  std::string partition;  // -p; empty = the cluster's default
  std::string time;       // -t, e.g. "00:30:00"; empty = the partition's default
  std::string mem;        // --mem, e.g. "4G"; empty = the cluster's default
  int array_max = 0;      // at most this many tasks of an array at once (%K); 0 = no limit
  int cpus_per_task = 1;  // -c, and --threads of each stage
  std::string sbatch = "sbatch";  // program names (looked up on PATH)
  std::string squeue = "squeue";
  double poll_s = 2.0;  // squeue interval while waiting

  void Check() const;
};

// sbatch's arguments for an array of `tasks` tasks running `script`, with its output in
// `log_pattern` (%a = the task index); after `after_job` (when set) with aftercorr:
// task i starts when task i of that job ended ok, and is cancelled when it failed
// (--kill-on-invalid-dep=yes), so one session's failure stops only its own chain.
std::vector<std::string> SbatchArguments(const SlurmOptions& options, const std::string& name,
                                         int tasks, const std::filesystem::path& script,
                                         const std::filesystem::path& log_pattern,
                                         const std::optional<std::string>& after_job);

// The job id of `sbatch --parsable`'s answer ("1234" or "1234;cluster"); nothing when
// it is not one.
std::optional<std::string> ParseSbatchJobId(std::string_view answer);

// squeue's arguments listing `jobs`' queued or running tasks, one per line.
std::vector<std::string> SqueueArguments(const std::vector<std::string>& jobs);

// A shell word: `text` single-quoted when it holds anything but [A-Za-z0-9_./=:,@+-].
std::string ShellQuote(const std::string& text);

}  // namespace hoikit
