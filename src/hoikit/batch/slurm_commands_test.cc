#include "hoikit/batch/slurm_commands.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hoikit/testing/errors.h"

namespace hoikit {
namespace {

using ::testing::ElementsAre;

TEST(SlurmCommands, AnArrayAfterAnotherStartsTaskByTask) {
  SlurmOptions o;
  o.partition = "gpu";
  o.time = "00:10:00";
  o.array_max = 3;
  o.cpus_per_task = 2;
  EXPECT_THAT(SbatchArguments(o, "hoikit-track", 6, "/w/stage_1_track.sh", "/w/logs/track_%a.out",
                              std::string("41")),
              ElementsAre("--parsable", "--job-name=hoikit-track", "--array=0-5%3",
                          "--cpus-per-task=2", "--output=/w/logs/track_%a.out",
                          "--partition=gpu", "--time=00:10:00", "--dependency=aftercorr:41",
                          "--kill-on-invalid-dep=yes", "/w/stage_1_track.sh"));
  EXPECT_THAT(SbatchArguments(SlurmOptions{}, "x", 1, "s.sh", "l", std::nullopt),
              ElementsAre("--parsable", "--job-name=x", "--array=0-0", "--cpus-per-task=1",
                          "--output=l", "s.sh"));
}

TEST(SlurmCommands, ReadsTheParsableJobId) {
  EXPECT_EQ(ParseSbatchJobId("1234\n"), "1234");
  EXPECT_EQ(ParseSbatchJobId("77;cluster\n"), "77");
  EXPECT_EQ(ParseSbatchJobId("sbatch: error: Batch job submission failed"), std::nullopt);
  EXPECT_EQ(ParseSbatchJobId(""), std::nullopt);
}

TEST(SlurmCommands, QuotesShellWordsThatNeedIt) {
  EXPECT_EQ(ShellQuote("/data/s_01"), "/data/s_01");
  EXPECT_EQ(ShellQuote("a b"), "'a b'");
  EXPECT_EQ(ShellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(ShellQuote("$HOME"), "'$HOME'");
  EXPECT_EQ(ShellQuote(""), "''");
}

TEST(SlurmCommands, ChecksItsOptions) {
  SlurmOptions o;
  o.cpus_per_task = 0;
  EXPECT_THROW(o.Check(), Error);
  o = {};
  o.array_max = -1;
  EXPECT_THROW(o.Check(), Error);
}

}  // namespace
}  // namespace hoikit
