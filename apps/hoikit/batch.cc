// hoikit batch STAGE[,STAGE...] SESSIONS... [-- STAGE ARGUMENTS]: one or more session
// stages over many sessions, on this machine (--jobs) or on a Slurm cluster (--slurm),
// skipping sessions that did not change since their last batch (docs/batch.md).
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "batch_sessions.h"
#include "common.h"
#include "command.h"
#include "hoikit/batch/local_batch.h"
#include "hoikit/batch/slurm_batch.h"
#include "hoikit/core/error.h"
#include "hoikit/core/logging.h"
#include "hoikit/core/subprocess.h"
#include "hoikit/report/batch_report.h"
#include "version.h"

namespace hoikit::cli {
namespace {

struct BatchArgs {
  std::string stages;
  std::vector<std::string> sessions, outs;
  int jobs = 0;
  bool force = false, json = false, slurm = false, no_wait = false;
  SlurmBatchOptions slurm_options;
  std::string work = "hoikit_batch";
  int task_index = -1, task_stage = -1;  // one Slurm array task (hidden)
};

std::string StageHelp() {
  std::string text = "Stages, comma-separated, run in this order on each session:";
  for (const BatchStage& s : BatchStages()) {
    text += "\n  " + std::string(s.name) + ": " + std::string(s.summary);
  }
  return text;
}

void AddOptions(CLI::App& app, BatchArgs* a) {
  app.add_option("stages", a->stages, StageHelp())->required();
  app.add_option("sessions", a->sessions,
                 "Session folders, quoted glob patterns (\"data/*\"), or list files (one "
                 "folder per line)")
      ->required();
  app.add_option("--jobs", a->jobs,
                 "Sessions at once on this machine (default 0: one per core); each stage "
                 "process gets --threads cores/jobs");
  app.add_flag("--force", a->force, "Run sessions that are up to date too");
  app.add_option("--out", a->outs,
                 "Summary table: FILE.csv and/or FILE.json (repeatable)")
      ->allow_extra_args(false);  // one file per --out; later words are sessions
  app.add_flag("--json", a->json, "Print the summary table as JSON on stdout");
  app.add_flag("--slurm", a->slurm, "Submit one Slurm job array per stage (sbatch)");
  SlurmOptions& s = a->slurm_options.slurm;
  app.add_option("--partition", s.partition, "--slurm: the partition (default: the cluster's)");
  app.add_option("--time", s.time, "--slurm: time limit per task, e.g. 00:30:00");
  app.add_option("--mem", s.mem, "--slurm: memory per task, e.g. 4G");
  app.add_option("--array-max", s.array_max,
                 "--slurm: at most this many tasks of an array at once (0: no limit)")
      ->capture_default_str();
  app.add_option("--cpus-per-task", s.cpus_per_task,
                 "--slurm: cores per task, given to each stage as --threads")
      ->capture_default_str();
  app.add_option("--work", a->work,
                 "--slurm: folder for the job scripts, the session list and Slurm's logs "
                 "(on the shared filesystem)")
      ->capture_default_str();
  app.add_flag("--no-wait", a->no_wait, "--slurm: submit and return (job ids on stdout)");
  app.add_option("--poll", s.poll_s, "--slurm: squeue interval while waiting, s")
      ->capture_default_str();
  app.add_option("--sbatch", s.sbatch, "--slurm: the sbatch program")->capture_default_str();
  app.add_option("--squeue", s.squeue, "--slurm: the squeue program")->capture_default_str();
  app.add_option("--task-index", a->task_index)->group("");  // what a Slurm task runs
  app.add_option("--task-stage", a->task_stage)->group("");
  app.footer(
      "Arguments after -- go to every stage (e.g. -- --pad 0.002). Each session's "
      "manifest, stage logs and JSON summaries are in SESSION/.hoikit_batch/. Exit "
      "code: 0 when every session is ok or up to date, else the first failed "
      "session's.");
}

int ExitCode(const std::vector<BatchSessionResult>& results) {
  for (const BatchSessionResult& r : results) {
    if (r.status == SessionStatus::kFailed) return r.exit_code == 0 ? 1 : r.exit_code;
  }
  return 0;
}

int RunTask(const BatchArgs& a, const BatchRun& run) {
  const std::vector<std::filesystem::path> list = ExpandSessions(a.sessions);
  if (a.task_index < 0 || a.task_index >= static_cast<int>(list.size()) || a.task_stage < 0 ||
      a.task_stage >= static_cast<int>(run.stages.size())) {
    ThrowUsage("--task-index " + std::to_string(a.task_index) + " / --task-stage " +
               std::to_string(a.task_stage) + " is outside the list's " +
               std::to_string(list.size()) + " sessions and " +
               std::to_string(run.stages.size()) + " stages");
  }
  const BatchSessionResult r =
      RunSessionStages(list[a.task_index], run, a.task_stage, a.task_stage);
  std::fprintf(stderr, "%s\n", BatchSessionLine(r).c_str());
  return ExitCode({r});
}

}  // namespace

int RunBatch(int argc, char** argv) {
  // Everything after "--" goes to the stages, untouched by this command's parser.
  int own = argc;
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]) == "--") {
      own = i;
      break;
    }
  }
  BatchRun run;
  for (int i = own + 1; i < argc; ++i) run.arguments.emplace_back(argv[i]);
  CLI::App app(
      "Run session stages over many sessions, on this machine or on a Slurm cluster; "
      "sessions whose files did not change since their last batch are skipped",
      "hoikit batch");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  BatchArgs a;
  AddOptions(app, &a);
  return RunGuarded(app, own, argv, [&] {
    ApplyCommonFlags(flags);
    run.hoikit = CurrentExecutable(argv[0]);
    run.version = kVersion;
    run.stages = ParseBatchStages(a.stages);
    if (a.task_index >= 0 || a.task_stage >= 0) {
      run.threads = flags.threads > 0 ? flags.threads : 1;
      return RunTask(a, run);
    }
    const std::vector<std::filesystem::path> sessions = ExpandSessions(a.sessions);
    std::vector<BatchSessionResult> results;
    if (a.slurm) {
      a.slurm_options.work = a.work;
      a.slurm_options.force = a.force;
      a.slurm_options.wait = !a.no_wait;
      a.slurm_options.stage_arguments = run.arguments;
      run.threads = a.slurm_options.slurm.cpus_per_task;
      SlurmSubmission submission;
      int last = -1;
      results = RunSlurmBatch(sessions, run, a.slurm_options, &submission, [&](int queued) {
        if (queued != last) spdlog::info("batch: {} Slurm tasks queued or running", queued);
        last = queued;
      });
      if (a.no_wait) {
        for (const std::string& id : submission.job_ids) std::printf("%s\n", id.c_str());
        return 0;
      }
    } else {
      LocalBatchOptions options;
      options.jobs = a.jobs > 0 ? a.jobs : ThreadsPerJob(flags.threads, 1);
      options.force = a.force;
      run.threads = ThreadsPerJob(flags.threads, options.jobs);
      std::mutex log;
      results = RunLocalBatch(sessions, run, options, [&](const BatchSessionResult& r) {
        const std::lock_guard<std::mutex> lock(log);
        spdlog::info("{}", BatchSessionLine(r));
      });
    }
    for (const std::string& out : a.outs) WriteBatchTable(out, results);
    PrintBatchReport(results, a.json, stdout);
    return ExitCode(results);
  });
}

}  // namespace hoikit::cli
