#include "hoikit/testing/temp_dir.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace hoikit {
namespace {

TEST(TempDir, IsFreshAndRemovedAfterwards) {
  std::filesystem::path path;
  {
    const testing::TempDir dir;
    path = dir.path();
    EXPECT_TRUE(std::filesystem::is_directory(path));
    EXPECT_TRUE(std::filesystem::is_empty(path));
    EXPECT_NE(path.filename().string().find("TempDir_IsFreshAndRemovedAfterwards"),
              std::string::npos);
    testing::WriteText(dir / "a.txt", "text\n");
    EXPECT_EQ(testing::ReadText(dir / "a.txt"), "text\n");
  }
  if (std::getenv("HOIKIT_KEEP_TEST_FILES") == nullptr) {
    EXPECT_FALSE(std::filesystem::exists(path));
  }
}

TEST(TempDir, NamedForASuite) {
  const testing::TempDir dir("shared_session");
  EXPECT_NE(dir.path().filename().string().find("hoikit_shared_session_"),
            std::string::npos);
}

}  // namespace
}  // namespace hoikit
