#include "hoikit/core/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>

#include "hoikit/core/error.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;

// The kind of the error RequireInputFile throws for `path`, after checking that the
// message names the path.
ErrorKind KindFor(const fs::path& path) {
  try {
    RequireInputFile(path);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    return e.kind();
  }
  ADD_FAILURE() << "no error for " << path;
  return ErrorKind::kInternal;
}

TEST(RequireInputFile, AMissingFileIsBadInput) {
  const testing::TempDir dir;
  EXPECT_EQ(KindFor(dir / "missing.csv"), ErrorKind::kBadInput);
  EXPECT_EQ(KindFor(dir / "no_folder" / "missing.csv"), ErrorKind::kBadInput);
}

TEST(RequireInputFile, AFolderIsBadInput) {
  const testing::TempDir dir;
  EXPECT_EQ(KindFor(dir.path()), ErrorKind::kBadInput);
}

TEST(RequireInputFile, UnderAFileIsBadInput) {
  const testing::TempDir dir;
  testing::WriteText(dir / "plain", "x");
  EXPECT_EQ(KindFor(dir / "plain" / "x.csv"), ErrorKind::kBadInput);
}

// A link loop exists but the system refuses to resolve it: I/O, not the data.
TEST(RequireInputFile, ALinkLoopIsAnIoError) {
  const testing::TempDir dir;
  fs::create_symlink("b", dir / "a");
  fs::create_symlink("a", dir / "b");
  EXPECT_EQ(KindFor(dir / "a"), ErrorKind::kIo);
}

TEST(RequireInputFile, AFileWithoutReadPermissionIsAnIoError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads every file";
  const testing::TempDir dir;
  testing::WriteText(dir / "secret.csv", "a\n1\n");
  fs::permissions(dir / "secret.csv", fs::perms::none);
  EXPECT_EQ(KindFor(dir / "secret.csv"), ErrorKind::kIo);
}

TEST(RequireInputFile, AReadableFileOrFifoPasses) {
  const testing::TempDir dir;
  testing::WriteText(dir / "ok.csv", "a\n1\n");
  EXPECT_NO_THROW(RequireInputFile(dir / "ok.csv"));
  ASSERT_EQ(mkfifo((dir / "pipe").c_str(), 0600), 0);
  EXPECT_NO_THROW(RequireInputFile(dir / "pipe"));  // without waiting for a writer
}

TEST(ThrowCannotRead, SaysWhatWasReadAndWhy) {
  const testing::TempDir dir;
  try {
    ThrowCannotRead(dir / "k.jsonl", "cannot read keypoints");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(e.message().find("cannot read keypoints: no such file"), std::string::npos)
        << e.message();
  }
}

}  // namespace
}  // namespace hoikit
