#include "hoikit/io/hands/sync_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

TEST(SyncFilesTest, TimestampsRoundTripAndDuplicatesAreRefused) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("hoikit_handio_sync_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  FrameTimes times{"a", {0, 1, 2}, {0.0, 0.0333, 0.0667}};
  WriteTimestampsCsv(dir / "a.csv", times);
  const FrameTimes read = ReadTimestampsCsv(dir / "a.csv", "a");
  EXPECT_EQ(read.frames, times.frames);
  EXPECT_EQ(read.t, times.t);
  times.frames[2] = 1;
  WriteTimestampsCsv(dir / "b.csv", times);
  try {
    ReadTimestampsCsv(dir / "b.csv", "b");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 4);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hoikit
