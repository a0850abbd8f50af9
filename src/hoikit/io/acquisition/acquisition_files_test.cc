// The acquisition's own files: the capture manifest and the raw force counts, written
// and read back exactly, and their bad-input errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hoikit/io/acquisition/capture_manifest.h"
#include "hoikit/io/acquisition/forces_raw_csv.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using ::testing::HasSubstr;
using testing::ErrorMessage;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

CaptureManifest TwoSteps() {
  CaptureManifest m;
  m.header = {20, 3200, {"left", "right"}, {"thumb", "index"}, "FAKE-1", "0.1.0", 300,
              1500, 5};
  m.steps.push_back({0, 0, 0.0, 1, 10422, "2025-03-01T10:15:02.125Z", 0, {4.01, 1.37},
                     {2210.4, 1320}});
  m.steps.push_back({1, 160, 0.1 * 3.14159, 3, 11161, "2025-03-01T10:15:03.000Z", 1,
                     {3.99, 1.41}, {2200, 1333.6}});
  return m;
}

TEST(CaptureManifest, RoundTripsExactly) {
  TempDir dir;
  const CaptureManifest m = TwoSteps();
  WriteCaptureManifest(dir / "manifest.jsonl", m);
  const CaptureManifest back = ReadCaptureManifest(dir / "manifest.jsonl");
  EXPECT_EQ(back.header.cameras, m.header.cameras);
  EXPECT_EQ(back.header.sensors, m.header.sensors);
  EXPECT_EQ(back.header.steps_per_rev, 3200);
  EXPECT_EQ(back.header.fsr_samples, 5);
  ASSERT_EQ(back.steps.size(), 2u);
  EXPECT_EQ(back.steps[1].position, 160);
  EXPECT_EQ(back.steps[1].rotation_rad, m.steps[1].rotation_rad);
  EXPECT_EQ(back.steps[1].force_n, m.steps[1].force_n);
  EXPECT_EQ(back.steps[1].raw, m.steps[1].raw);
  EXPECT_EQ(back.steps[1].time, m.steps[1].time);
  EXPECT_EQ(back.steps[1].retriggers, 1);
  // One line per step after the header.
  const std::string text = ReadText(dir / "manifest.jsonl");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
}

TEST(CaptureManifest, BadLinesNameLineAndKey) {
  TempDir dir;
  WriteCaptureManifest(dir / "m.jsonl", TwoSteps());
  std::string text = ReadText(dir / "m.jsonl");
  const std::string good = text;

  text.replace(text.find("\"force_n\":[3.99,1.41]"), 21, "\"force_n\":[3.99]");
  WriteText(dir / "m.jsonl", text);
  std::string message = ErrorMessage([&] { ReadCaptureManifest(dir / "m.jsonl"); });
  EXPECT_THAT(message, HasSubstr("m.jsonl:3: force_n"));

  text = good;
  text.replace(text.find("\"step\":1"), 8, "\"step\":0");
  WriteText(dir / "m.jsonl", text);
  EXPECT_THAT(ErrorMessage([&] { ReadCaptureManifest(dir / "m.jsonl"); }),
              HasSubstr("m.jsonl:3: step: step 0 listed twice"));

  WriteText(dir / "m.jsonl", good + "{not json\n");
  EXPECT_THAT(ErrorMessage([&] { ReadCaptureManifest(dir / "m.jsonl"); }),
              HasSubstr("m.jsonl:4: not a JSON object"));

  text = good;
  text.replace(text.find("hoikit-capture"), 14, "something-else");
  WriteText(dir / "m.jsonl", text);
  EXPECT_THAT(ErrorMessage([&] { ReadCaptureManifest(dir / "m.jsonl"); }),
              HasSubstr("m.jsonl:1: format"));
}

TEST(RawForcesCsv, RoundTripsExactly) {
  TempDir dir;
  RawForceReadings r;
  r.sensors = {"thumb", "index"};
  r.steps.push_back({0, 0.0, 5, {2210.4, 1320}});
  r.steps.push_back({1, 0.3141592653589793, 5, {2200, 4095}});
  WriteRawForcesCsv(dir / "raw.csv", r);
  EXPECT_THAT(ReadText(dir / "raw.csv"),
              HasSubstr("step,rotation_rad,samples,thumb_raw,index_raw\n"));
  const RawForceReadings back = ReadRawForcesCsv(dir / "raw.csv");
  EXPECT_EQ(back.sensors, r.sensors);
  ASSERT_EQ(back.steps.size(), 2u);
  EXPECT_EQ(back.steps[1].rotation_rad, r.steps[1].rotation_rad);
  EXPECT_EQ(back.steps[0].raw_counts, r.steps[0].raw_counts);
  EXPECT_EQ(back.steps[1].samples, 5);
}

TEST(RawForcesCsv, BadValuesNameLineAndColumn) {
  TempDir dir;
  WriteText(dir / "raw.csv", "step,rotation_rad,samples,thumb_raw\n0,0,5,5000\n");
  EXPECT_THAT(ErrorMessage([&] { ReadRawForcesCsv(dir / "raw.csv"); }),
              HasSubstr("raw.csv:2: thumb_raw"));
  WriteText(dir / "raw.csv", "step,rotation_rad,samples,thumb_n\n0,0,5,5\n");
  EXPECT_THAT(ErrorMessage([&] { ReadRawForcesCsv(dir / "raw.csv"); }),
              HasSubstr("thumb_n: unexpected column"));
  RawForceReadings bad;
  bad.sensors = {"thumb"};
  bad.steps.push_back({0, 0.0, 0, {1}});
  EXPECT_THAT(ErrorMessage([&] { WriteRawForcesCsv(dir / "x.csv", bad); }, ErrorKind::kInternal),
              HasSubstr("no sample"));
}

}  // namespace
}  // namespace hoikit
