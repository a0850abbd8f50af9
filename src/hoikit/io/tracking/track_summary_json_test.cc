// results/track_summary.json: the document's keys, and the reprojection figures
// `hoikit compare` reads back.
#include "hoikit/io/tracking/track_summary_json.h"

#include <gtest/gtest.h>

#include <fstream>

#include "hoikit/core/error.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

// One step: the object at 3 cameras, the thumb seen by none; object and thumb tables.
TrackRunRecord SmallRecord() {
  TrackRunRecord record;
  record.rig = "session/results/rig.yaml";
  record.cameras = {"left", "right", "top"};
  record.fingers = {"thumb"};
  record.steps_total = 1;
  record.detections = 12;
  StepTrack& step = record.result.steps.emplace_back();
  step.object.ok = true;
  step.object.num_cameras = 3;
  step.object.num_markers = 9;
  step.object.mean_px = 0.25;
  step.object.rms_px = 0.5;
  BodyPoseResult& thumb = step.fingers.emplace_back();
  thumb.failure = "seen by no camera";
  for (const char* body : {"object", "thumb"}) {
    BodyErrorTable& table = record.tables.emplace_back();
    table.body = body;
    ErrorTableRow& overall = table.rows.emplace_back();
    overall.camera = "overall";
    overall.stats.mean_px = body == std::string("object") ? 0.125 : 0.375;
    overall.stats.rms_px = 0.5;
  }
  record.seconds = 1.5;
  return record;
}

TEST(TrackSummaryJson, HoldsTheStepsAndTheBodiesFigures) {
  const nlohmann::json j = TrackSummaryJson(SmallRecord());
  EXPECT_EQ(j["rig"], "session/results/rig.yaml");
  EXPECT_EQ(j["steps_total"], 1);
  EXPECT_EQ(j["object"]["steps_tracked"], 1);
  EXPECT_EQ(j["object"]["reproj_mean_px"], 0.125);
  EXPECT_EQ(j["fingertips"]["thumb"]["steps_tracked"], 0);
  EXPECT_EQ(j["fingertips"]["thumb"]["steps_without_pose"], nlohmann::json::array({0}));
  EXPECT_EQ(j["steps"][0]["object"]["num_cameras"], 3);
  EXPECT_FALSE(j["steps"][0]["object"].contains("rot_sigma_deg"));  // no covariance
  EXPECT_EQ(j["steps"][0]["fingers"]["thumb"]["failure"], "seen by no camera");
  EXPECT_EQ(j["timing_s"]["total"], 1.5);
}

TEST(TrackSummaryJson, ReadsBackTheReprojectionFigures) {
  const testing::TempDir dir;
  const auto path = dir / "track_summary.json";
  EXPECT_FALSE(ReadTrackSummaryReprojection(path).object_mean_px.has_value());
  WriteTrackSummaryJson(path, SmallRecord());
  const std::string text = testing::ReadText(path);
  EXPECT_EQ(text, TrackSummaryJson(SmallRecord()).dump(2) + "\n");
  const TrackSummaryReprojection back = ReadTrackSummaryReprojection(path);
  EXPECT_EQ(back.object_mean_px, 0.125);
  ASSERT_EQ(back.fingertip_mean_px.count("thumb"), 1u);
  EXPECT_EQ(back.fingertip_mean_px.at("thumb"), 0.375);
}

TEST(TrackSummaryJson, RefusesAFileThatIsNotJson) {
  const testing::TempDir dir;
  const auto path = dir / "track_summary.json";
  std::ofstream(path) << "{\"object\": ";
  try {
    ReadTrackSummaryReprojection(path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(FormatError(e).find("track_summary.json"), std::string::npos);
    EXPECT_NE(FormatError(e).find("malformed JSON"), std::string::npos);
  }
}

}  // namespace
}  // namespace hoikit
