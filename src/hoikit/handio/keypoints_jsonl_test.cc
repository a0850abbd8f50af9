#include "hoikit/handio/keypoints_jsonl.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "hoikit/core/error.h"
#include "hoikit/handio/sync_files.h"

namespace hoikit::handio {
namespace {

std::string Line(int frame, const std::string& camera) {
  std::string points;
  for (int k = 0; k < 21; ++k) {
    points +=
        (k ? "," : "") + std::string("[") + std::to_string(100 + k) + ", 50.5, 0.9]";
  }
  return "{\"frame\": " + std::to_string(frame) + ", \"camera\": \"" + camera +
         "\", \"t\": 0.25, \"hands\": [{\"side\": \"left\", \"score\": 0.8, "
         "\"keypoints\": [" +
         points + "]}]}";
}

TEST(KeypointsJsonlTest, MalformedLinesAreReportedWithTheirNumberAndSkipped) {
  const std::string text = Line(1, "a") +
                           "\n\n{\"frame\": 2, \"hands\": [{\"side\": "
                           "\"up\", \"keypoints\": []}]}\nnot json\n" +
                           Line(3, "a") + "\n";
  const KeypointStream stream = ParseKeypointsJsonl(text);
  ASSERT_EQ(stream.frames.size(), 2u);
  EXPECT_EQ(stream.frames[1].frame, 3);
  ASSERT_EQ(stream.skipped.size(), 2u);
  EXPECT_EQ(stream.skipped[0].line, 3);
  EXPECT_NE(stream.skipped[0].message.find("up"), std::string::npos);
  EXPECT_EQ(stream.skipped[1].line, 4);
}

TEST(KeypointsJsonlTest, RoundTripKeepsValuesAndMissingKeypoints) {
  KeypointStream stream = ParseKeypointsJsonl(Line(7, "cam1"));
  ASSERT_EQ(stream.frames.size(), 1u);
  KeypointFrame frame = stream.frames[0];
  frame.hands[0].keypoints[4].score = 0.0;  // not detected
  const KeypointStream again = ParseKeypointsJsonl(KeypointFrameToJson(frame));
  ASSERT_EQ(again.frames.size(), 1u);
  const HandDetection& hand = again.frames[0].hands[0];
  EXPECT_EQ(hand.side, HandSide::kLeft);
  EXPECT_EQ(again.frames[0].camera, "cam1");
  EXPECT_DOUBLE_EQ(again.frames[0].t, 0.25);
  EXPECT_DOUBLE_EQ(hand.keypoints[3].pixel.x(), 103.0);
  EXPECT_DOUBLE_EQ(hand.keypoints[3].score, 0.9);
  EXPECT_EQ(hand.keypoints[4].score, 0.0);
  EXPECT_FALSE(ParseKeypointsJsonl(KeypointFrameToJson(frame, false)).has_time[0]);
}

TEST(SyncFilesTest, TimestampsRoundTripAndDuplicatesAreRefused) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "hoikit_handio_sync_test";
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
}  // namespace hoikit::handio
