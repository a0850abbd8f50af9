#include "hoikit/testing/temp_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hoikit::testing {
namespace {

// The running test's suite and name, '/' of parameterised tests replaced by '_'.
std::string CurrentTestName() {
  const ::testing::TestInfo* info =
      ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info == nullptr ? std::string("no_test")
                                     : std::string(info->test_suite_name()) + "_" +
                                           info->name();
  std::replace(name.begin(), name.end(), '/', '_');
  return name;
}

std::filesystem::path MakeFolder(const std::string& name) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("hoikit_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
  return path;
}

}  // namespace

TempDir::TempDir() : path_(MakeFolder(CurrentTestName())) {}

TempDir::TempDir(const std::string& name) : path_(MakeFolder(name)) {}

TempDir::~TempDir() {
  if (std::getenv("HOIKIT_KEEP_TEST_FILES") == nullptr) {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
}

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteText(const std::filesystem::path& path, const std::string& text) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace hoikit::testing
