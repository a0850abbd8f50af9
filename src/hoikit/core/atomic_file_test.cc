#include "hoikit/core/atomic_file.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace hoikit
