#include "hoikit/core/subprocess.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <thread>

#include "hoikit/core/error.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using ::testing::HasSubstr;

std::string Read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(RunProcess, CapturesBothStreamsAndTheExitCode) {
  const ProcessResult r =
      RunProcess("/bin/sh", {"-c", "echo out; echo err >&2; exit 3"}, "");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.standard_output, "out\n");
  EXPECT_EQ(r.standard_error, "err\n");
}

TEST(RunProcess, ArgumentsAreNotInterpretedByAShell) {
  const ProcessResult r = RunProcess("/bin/echo", {"a b", "$HOME", "*"}, "");
  EXPECT_EQ(r.standard_output, "a b $HOME *\n");
}

TEST(RunProcess, ASignalIs128PlusItsNumber) {
  EXPECT_EQ(RunProcess("/bin/sh", {"-c", "kill -9 $$"}, "").exit_code, 128 + 9);
}

TEST(RunProcess, AMissingProgramIsAnIoErrorNamingIt) {
  try {
    RunProcess("/nonexistent/tool", {}, "install it");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/tool"));
    EXPECT_THAT(e.what(), HasSubstr("install it"));
  }
}

TEST(RunProcess, ThreadsRunProcessesAtOnceWithoutMixingTheirOutput) {
  std::vector<std::string> outputs(8);
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i) {
    threads.emplace_back([i, &outputs] {
      outputs[i] = RunProcess("/bin/echo", {std::to_string(i)}, "").standard_output;
    });
  }
  for (std::thread& t : threads) t.join();
  for (int i = 0; i < 8; ++i) EXPECT_EQ(outputs[i], std::to_string(i) + "\n");
}

TEST(RunProcessToFiles, WritesTheStreamsToFilesOrOneFileForBoth) {
  testing::TempDir dir;
  const ProcessResult r = RunProcessToFiles(
      "/bin/sh", {"-c", "echo out; echo err >&2"}, dir / "o", dir / "e", "");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(r.standard_output.empty());
  EXPECT_EQ(Read(dir / "o"), "out\n");
  EXPECT_EQ(Read(dir / "e"), "err\n");
  RunProcessToFiles("/bin/sh", {"-c", "echo out; echo err >&2"}, dir / "log", dir / "log",
                    "");
  EXPECT_EQ(Read(dir / "log"), "out\nerr\n");
}

TEST(RunProcessToFiles, AnUnwritableLogIsAnIoErrorNamingIt) {
  try {
    RunProcessToFiles("/bin/true", {}, "/nonexistent/dir/log", "/nonexistent/dir/log", "");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/dir/log"));
  }
}

}  // namespace
}  // namespace hoikit
