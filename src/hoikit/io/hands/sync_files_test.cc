#include "hoikit/io/hands/sync_files.h"

#include <gtest/gtest.h>

#include "hoikit/core/error.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

TEST(SyncFilesTest, TimestampsRoundTripAndDuplicatesAreRefused) {
  const testing::TempDir dir;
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
}

}  // namespace
}  // namespace hoikit
