// Session tasks and local batches against a stand-in for hoikit: a shell script that
// behaves as a stage does (reads the session, writes into it, prints a JSON summary on
// stdout, messages on stderr, exit 3 on bad input), so these tests need no real session.
#include "hoikit/batch/session_task.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "hoikit/batch/local_batch.h"
#include "hoikit/io/batch/batch_manifest.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// $1 = the stage's command, $2 = SESSION, $3 = --json, $4 = --threads, $5 = N, then
// the batch's stage arguments.
constexpr const char* kFakeHoikit = R"(#!/bin/sh
stage=$1 session=$2 threads=$5
if [ -e "$session/broken" ]; then
  echo "hoikit $stage: $session/broken: line 1: not a session" >&2
  exit 3
fi
echo "$stage ran" >> "$session/ran.txt"
echo "$stage: done" >&2
printf '{"stage": "%s", "threads": %s, "nested": {"x": 1.5}, "list": [1, 2]}\n' "$stage" "$threads"
)";

class SessionTask : public ::testing::Test {
 protected:
  void SetUp() override {
    run_.hoikit = dir_ / "fake_hoikit";
    testing::WriteText(run_.hoikit, kFakeHoikit);
    ::chmod(run_.hoikit.c_str(), 0755);
    run_.version = "test";
    run_.stages = ParseBatchStages("calibrate,locate");
    for (const char* name : {"a", "b", "c"}) {
      testing::WriteText(dir_ / name / "session.yaml", std::string("name: ") + name + "\n");
    }
  }

  std::string Ran(const char* session) { return testing::ReadText(dir_ / session / "ran.txt"); }

  testing::TempDir dir_;
  BatchRun run_;
};

TEST_F(SessionTask, RunsEveryStageAndRecordsItsSummary) {
  const BatchSessionResult r = RunSessionStages(dir_ / "a", run_, 0, 1);
  EXPECT_EQ(r.status, SessionStatus::kOk);
  EXPECT_EQ(Ran("a"), "calibrate ran\nlocate ran\n");
  const BatchManifest m = ReadBatchManifest(BatchManifestPath(dir_ / "a"));
  EXPECT_EQ(m.key, "calibrate,locate |  | hoikit test");
  ASSERT_EQ(m.stages.size(), 2u);
  EXPECT_EQ(m.stages[1].summary["stage"], "locate");
  EXPECT_EQ(m.stages[1].summary["threads"], 1);
  EXPECT_EQ(testing::ReadText(dir_ / "a" / kBatchFolder / "locate.log"), "locate: done\n");
  // The recorded files are the session's after the run, the batch folder left out.
  ASSERT_EQ(m.files.size(), 2u);
  EXPECT_EQ(m.files[0].path, "ran.txt");
  EXPECT_EQ(m.files[1].path, "session.yaml");
}

TEST_F(SessionTask, IsUpToDateUntilAFileChangesOrTheRunDiffers) {
  EXPECT_FALSE(SessionIsUpToDate(dir_ / "a", run_));
  RunSessionStages(dir_ / "a", run_, 0, 1);
  EXPECT_TRUE(SessionIsUpToDate(dir_ / "a", run_));
  BatchRun other = run_;
  other.arguments = {"--pad", "0.002"};
  EXPECT_FALSE(SessionIsUpToDate(dir_ / "a", other)) << "other stage arguments";
  testing::WriteText(dir_ / "a" / "session.yaml", "name: A\n");  // same size, new content
  EXPECT_FALSE(SessionIsUpToDate(dir_ / "a", run_));
  RunSessionStages(dir_ / "a", run_, 0, 1);
  testing::WriteText(dir_ / "a" / "extra.csv", "");
  EXPECT_FALSE(SessionIsUpToDate(dir_ / "a", run_)) << "an added file";
  RunSessionStages(dir_ / "a", run_, 0, 1);
  fs::remove(dir_ / "a" / "extra.csv");
  EXPECT_FALSE(SessionIsUpToDate(dir_ / "a", run_)) << "a removed file";
}

TEST_F(SessionTask, AFailedStageStopsTheChainWithItsMessageAndLog) {
  testing::WriteText(dir_ / "b" / "broken", "");
  const BatchSessionResult r = RunSessionStages(dir_ / "b", run_, 0, 1);
  EXPECT_EQ(r.status, SessionStatus::kFailed);
  EXPECT_EQ(r.failed_stage, "calibrate");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_THAT(r.message, HasSubstr("broken: line 1: not a session"));
  EXPECT_FALSE(fs::exists(dir_ / "b" / "ran.txt")) << "locate must not run";
  EXPECT_FALSE(SessionIsUpToDate(dir_ / "b", run_));
  EXPECT_TRUE(ReadBatchManifest(BatchManifestPath(dir_ / "b")).files.empty());
}

TEST_F(SessionTask, ALaterStageNeedsTheEarlierOneOk) {
  // What Slurm's arrays do: stage 0 in one task, stage 1 in the next.
  EXPECT_EQ(RunSessionStages(dir_ / "a", run_, 0, 0).status, SessionStatus::kOk)
      << "the task's own stage ended ok";
  EXPECT_EQ(SessionResultFromManifest(dir_ / "a", run_).status, SessionStatus::kFailed);
  EXPECT_FALSE(SessionIsUpToDate(dir_ / "a", run_)) << "locate has not run";
  EXPECT_EQ(RunSessionStages(dir_ / "a", run_, 1, 1).status, SessionStatus::kOk);
  EXPECT_TRUE(SessionIsUpToDate(dir_ / "a", run_));
  const BatchSessionResult c = RunSessionStages(dir_ / "c", run_, 1, 1);
  EXPECT_EQ(c.status, SessionStatus::kFailed);
  EXPECT_EQ(Ran("c"), "") << "locate without calibrate";
}

TEST_F(SessionTask, ANonFolderFailsWithoutRunning) {
  const BatchSessionResult r = RunSessionStages(dir_ / "none", run_, 0, 1);
  EXPECT_EQ(r.status, SessionStatus::kFailed);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_THAT(r.message, HasSubstr("not a session folder"));
}

TEST_F(SessionTask, ALocalBatchRunsEachSessionOnceAndSkipsThemAfterwards) {
  testing::WriteText(dir_ / "b" / "broken", "");
  const std::vector<fs::path> sessions = {dir_ / "a", dir_ / "b", dir_ / "c", dir_ / "none"};
  LocalBatchOptions options;
  options.jobs = 2;
  std::vector<BatchSessionResult> r = RunLocalBatch(sessions, run_, options);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].status, SessionStatus::kOk);
  EXPECT_EQ(r[1].status, SessionStatus::kFailed);
  EXPECT_EQ(r[2].status, SessionStatus::kOk);
  EXPECT_EQ(r[3].status, SessionStatus::kFailed);
  EXPECT_EQ(Ran("a"), "calibrate ran\nlocate ran\n");

  fs::remove(dir_ / "b" / "broken");  // the fix
  r = RunLocalBatch(sessions, run_, options);
  EXPECT_EQ(r[0].status, SessionStatus::kSkipped);
  EXPECT_EQ(r[0].stages.size(), 2u) << "a skipped session keeps its figures";
  EXPECT_EQ(r[1].status, SessionStatus::kOk);
  EXPECT_EQ(r[2].status, SessionStatus::kSkipped);
  EXPECT_EQ(Ran("a"), "calibrate ran\nlocate ran\n") << "not run again";
  options.force = true;
  RunLocalBatch({dir_ / "a"}, run_, options);
  EXPECT_EQ(Ran("a"), "calibrate ran\nlocate ran\ncalibrate ran\nlocate ran\n");
}

TEST(ThreadsPerJob, SplitsTheCoresWithoutOversubscribing) {
  EXPECT_EQ(ThreadsPerJob(8, 2), 4);
  EXPECT_EQ(ThreadsPerJob(8, 3), 2);
  EXPECT_EQ(ThreadsPerJob(2, 4), 1);
  EXPECT_GE(ThreadsPerJob(0, 1), 1);
}

}  // namespace
}  // namespace hoikit
