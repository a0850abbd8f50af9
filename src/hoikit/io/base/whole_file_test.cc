#include "hoikit/io/base/whole_file.h"

#include <gtest/gtest.h>

#include <string>

#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

TEST(ReadWholeFile, GivesTheBytesAsTheyAre) {
  const testing::TempDir dir;
  const std::string bytes = std::string("a,b\r\n1,2\n") + '\0' + "\xff";
  testing::WriteText(dir / "f.csv", bytes);
  EXPECT_EQ(ReadWholeFile(dir / "f.csv"), bytes);
  testing::WriteText(dir / "empty", "");
  EXPECT_EQ(ReadWholeFile(dir / "empty"), "");
}

TEST(ReadWholeFile, AMissingFileIsBadInputWithTheCallersWords) {
  const testing::TempDir dir;
  const std::string message = testing::ErrorMessage(
      [&] { ReadWholeFile(dir / "missing.json", "cannot read the calibration"); },
      ErrorKind::kBadInput);
  EXPECT_NE(message.find("cannot read the calibration"), std::string::npos) << message;
  EXPECT_NE(message.find("missing.json"), std::string::npos) << message;
}

}  // namespace
}  // namespace hoikit
