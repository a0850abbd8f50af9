#include "hoikit/core/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(WriteFileAtomic, WritesAndReplacesWithoutLeavingTemporaries) {
  const fs::path dir = fs::temp_directory_path() / "hoikit_atomic_test";
  fs::remove_all(dir);
  WriteFileAtomic(dir / "sub" / "a.txt", "first");
  WriteFileAtomic(dir / "sub" / "a.txt", "second");
  EXPECT_EQ(ReadAll(dir / "sub" / "a.txt"), "second");
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir / "sub")) ++files;
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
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
