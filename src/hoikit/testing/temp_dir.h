// Temporary folders and whole-file text helpers for tests.
#pragma once

#include <filesystem>
#include <string>

namespace hoikit::testing {

// A fresh folder under the system temporary folder, created (empty) on construction
// and removed with its contents on destruction; HOIKIT_KEEP_TEST_FILES=1 in the
// environment keeps it for inspection. CTest runs tests in parallel processes, so
// the name carries the process id.
class TempDir {
 public:
  // hoikit_<suite>_<test>_<pid>, named after the running test.
  TempDir();
  // hoikit_<name>_<pid>, e.g. for a folder shared by a test suite (SetUpTestSuite),
  // where no test is running.
  explicit TempDir(const std::string& name);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// The bytes of the file at `path`; empty when it cannot be read.
std::string ReadText(const std::filesystem::path& path);
// Writes `text` to `path` as it is (binary), replacing the file; creates its folders.
void WriteText(const std::filesystem::path& path, const std::string& text);

}  // namespace hoikit::testing
