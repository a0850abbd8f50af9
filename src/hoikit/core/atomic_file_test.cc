#include "hoikit/core/atomic_file.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>

#include "hoikit/core/error.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;

TEST(WriteFileAtomic, WritesAndReplacesWithoutLeavingTemporaries) {
  const testing::TempDir dir;
  WriteFileAtomic(dir / "sub" / "a.txt", "first");
  WriteFileAtomic(dir / "sub" / "a.txt", "second");
  EXPECT_EQ(testing::ReadText(dir / "sub" / "a.txt"), "second");
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir / "sub")) ++files;
  EXPECT_EQ(files, 1);
}

TEST(WriteFileAtomic, UnwritablePathIsAnIoError) {
  try {
    WriteFileAtomic("/proc/hoikit_cannot_write_here/x.txt", "x");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
    EXPECT_NE(std::string(e.what()).find("/proc/hoikit_cannot_write_here"),
              std::string::npos);
  }
}

TEST(WriteFileAtomic, FollowsASymbolicLinkAndKeepsIt) {
  const testing::TempDir dir;
  testing::WriteText(dir / "target.txt", "old");
  fs::create_symlink("target.txt", dir / "link.txt");
  WriteFileAtomic(dir / "link.txt", "new");
  EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
  EXPECT_EQ(fs::read_symlink(dir / "link.txt"), "target.txt");
  EXPECT_EQ(testing::ReadText(dir / "target.txt"), "new");
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 2);  // no temporary file left
}

TEST(WriteFileAtomic, ADanglingLinkChainCreatesItsFinalTarget) {
  const testing::TempDir dir;
  fs::create_directories(dir / "out");
  fs::create_symlink("out/second", dir / "first");
  fs::create_symlink("result.txt", dir / "out" / "second");
  WriteFileAtomic(dir / "first", "made");
  EXPECT_TRUE(fs::is_symlink(dir / "first"));
  EXPECT_TRUE(fs::is_symlink(dir / "out" / "second"));
  EXPECT_EQ(testing::ReadText(dir / "out" / "result.txt"), "made");
}

TEST(WriteFileAtomic, KeepsTheModeOfTheFileItReplaces) {
  const testing::TempDir dir;
  testing::WriteText(dir / "private.txt", "old");
  fs::permissions(dir / "private.txt", fs::perms::owner_read | fs::perms::owner_write);
  WriteFileAtomic(dir / "private.txt", "new");
  EXPECT_EQ(fs::status(dir / "private.txt").permissions(),
            fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(testing::ReadText(dir / "private.txt"), "new");
}

// A reader on the other end of a FIFO gets the content; the FIFO stays a FIFO. The
// read end is opened first without blocking, so that the write needs no thread and a
// FIFO replaced by a file leaves the reader with nothing instead of hanging.
std::string WriteToFifoAndRead(const fs::path& fifo, const fs::path& write_to) {
  const int fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  if (fd < 0) return "cannot open the fifo";
  WriteFileAtomic(write_to, "through the fifo");
  std::string received;
  char buffer[64];
  for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;)
    received.append(buffer, n);
  ::close(fd);
  return received;
}

TEST(WriteFileAtomic, WritesAFifoDirectly) {
  const testing::TempDir dir;
  ASSERT_EQ(mkfifo((dir / "pipe").c_str(), 0600), 0);
  EXPECT_EQ(WriteToFifoAndRead(dir / "pipe", dir / "pipe"), "through the fifo");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(dir / "pipe")));
}

TEST(WriteFileAtomic, WritesThroughALinkToAFifo) {
  const testing::TempDir dir;
  ASSERT_EQ(mkfifo((dir / "pipe").c_str(), 0600), 0);
  fs::create_symlink(dir / "pipe", dir / "link");
  EXPECT_EQ(WriteToFifoAndRead(dir / "pipe", dir / "link"), "through the fifo");
  EXPECT_TRUE(fs::is_symlink(dir / "link"));
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(dir / "pipe")));
}

// /proc/self/fd/N links to "pipe:[inode]", which is no path: the write must go
// through the link, not beside its target (as /dev/stdout does in a shell pipe).
TEST(WriteFileAtomic, WritesAPipeThroughProcSelfFd) {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  WriteFileAtomic("/proc/self/fd/" + std::to_string(fds[1]), "piped");
  ::close(fds[1]);
  char buffer[16] = {};
  EXPECT_EQ(::read(fds[0], buffer, sizeof buffer), 5);
  ::close(fds[0]);
  EXPECT_STREQ(buffer, "piped");
}

TEST(WriteFileAtomic, DashIsStandardOutput) {
  ::testing::internal::CaptureStdout();
  WriteFileAtomic("-", "to stdout\n");
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "to stdout\n");
}

TEST(WriteFileAtomic, AFolderIsRefusedAndKept) {
  const testing::TempDir dir;
  fs::create_directories(dir / "folder");
  try {
    WriteFileAtomic(dir / "folder", "x");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
    EXPECT_NE(std::string(e.what()).find("folder"), std::string::npos);
  }
  EXPECT_TRUE(fs::is_directory(dir / "folder"));
}

TEST(CreateOutputFolder, UnderAFileIsAnIoErrorNamingTheFolder) {
  const testing::TempDir dir;
  testing::WriteText(dir / "plain", "x");
  try {
    CreateOutputFolder(dir / "plain" / "sub");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
    EXPECT_NE(std::string(e.what()).find((dir / "plain" / "sub").string()),
              std::string::npos);
  }
  CreateOutputFolder(dir / "a" / "b");
  EXPECT_TRUE(fs::is_directory(dir / "a" / "b"));
}

}  // namespace
}  // namespace hoikit
