// hoikit handover as a stage on a small simulated session written to disk: the files
// it writes, the accuracy it reads back from the session's truth, and bad input (depth
// of the wrong size or type, unreadable or missing depth frames, a malformed line, an
// unknown object class) reported while the stream goes on.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "hoikit/core/error.h"
#include "hoikit/io/handover/depth_png.h"
#include "hoikit/pipeline/handover_live_depth.h"
#include "hoikit/pipeline/handover_stage.h"
#include "hoikit/pipeline/simulate_handover_stage.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using ::testing::HasSubstr;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

HandoverSimSessionOptions SmallSession() {
  HandoverSimSessionOptions o;
  o.world.sequences = 1;
  o.world.fps = 10.0;  // ~90 frames
  o.world.depth_drop_probability = 0.0;
  return o;
}

bool AnyWarning(const HandoverStageSummary& s, const std::string& text) {
  for (const std::string& w : s.warnings) {
    if (w.find(text) != std::string::npos) return true;
  }
  return false;
}

// One small session written once; a test that spoils files works on a copy.
class HandoverStage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    session_ = new TempDir("handover_stage_session");
    sim_ = new HandoverSimSessionSummary(WriteHandoverSimSession(session_->path(), SmallSession()));
  }
  static void TearDownTestSuite() {
    delete sim_;
    delete session_;
  }
  static TempDir* session_;
  static HandoverSimSessionSummary* sim_;
};
TempDir* HandoverStage::session_ = nullptr;
HandoverSimSessionSummary* HandoverStage::sim_ = nullptr;

TEST_F(HandoverStage, ASimulatedSessionWithItsTruth) {
  const TempDir& dir = *session_;
  const HandoverSimSessionSummary& sim = *sim_;
  HandoverStageOptions options;
  options.out_dir = dir / "out_truth";
  ASSERT_EQ(sim.sequences.size(), 1u);
  const HandoverStageSummary s = RunHandover(dir.path(), options);
  EXPECT_EQ(s.frames, sim.frames);
  EXPECT_EQ(s.depth_ok, sim.frames);
  EXPECT_EQ(s.warnings_total, 0);
  EXPECT_GT(s.gated_frames, 0);
  EXPECT_LT(s.gated_frames, s.frames);
  EXPECT_EQ(s.keypoint_solves, s.sequences[0].poses);
  EXPECT_LE(s.keypoint_solves, s.gated_frames);
  ASSERT_TRUE(s.accuracy);
  EXPECT_EQ(s.accuracy->frames, sim.frames);
  // At 10 fps the gate's hysteresis (counted in frames) costs three times the time of
  // the short states it does at 30 fps: 83.5 % of the frames measured.
  EXPECT_GT(s.accuracy->state_accuracy, 0.75);
  EXPECT_GT(s.accuracy->gate_precision, 0.9);
  EXPECT_EQ(s.accuracy->latency.missed, 0);
  // One JSON line per frame and the events.
  const std::string frames = ReadText(dir / "out_truth/seq000.jsonl");
  EXPECT_EQ(std::count(frames.begin(), frames.end(), '\n'), sim.frames);
  EXPECT_THAT(ReadText(dir / "out_truth/seq000_events.jsonl"), HasSubstr("\"released\""));
}

TEST_F(HandoverStage, BadFramesAreReportedAndTheStreamGoesOn) {
  const TempDir dir;
  std::filesystem::copy(session_->path(), dir.path(),
                        std::filesystem::copy_options::recursive |
                            std::filesystem::copy_options::overwrite_existing);
  const HandoverSimSessionSummary& sim = *sim_;
  const std::filesystem::path depth = dir / "depth/seq000";
  WriteDepthPng(DepthFramePath(depth, 5), DepthImage(100, 60));           // wrong size
  cv::imwrite(DepthFramePath(depth, 6).string(), cv::Mat(240, 424, CV_8UC1, 7));  // 8-bit
  WriteText(DepthFramePath(depth, 7), "not a png");                       // unreadable
  std::filesystem::remove(DepthFramePath(depth, 8));                      // missing
  // A malformed line, and the target's class unknown to the class table.
  std::istringstream in(ReadText(dir / "detections/seq000.jsonl"));
  std::string line, text;
  for (int n = 1; std::getline(in, line); ++n) {
    if (n == 3) line = "{\"frame\": 2, \"hands\": [";
    for (std::size_t at; (at = line.find("\"class\":\"cup\"")) != std::string::npos;) {
      line.replace(at, 13, "\"class\":\"teapot\"");
    }
    text += line + "\n";
  }
  WriteText(dir / "detections/seq000.jsonl", text);

  HandoverStageOptions options;
  options.out_dir = dir / "out_bad";
  const HandoverStageSummary s = RunHandover(dir.path(), options);
  EXPECT_EQ(s.frames, sim.frames - 1);
  EXPECT_EQ(s.skipped_lines, 1);
  EXPECT_EQ(s.depth_bad, 3);
  EXPECT_EQ(s.depth_missing, 1);
  EXPECT_EQ(s.depth_ok, sim.frames - 5);
  EXPECT_TRUE(AnyWarning(s, "seq000.jsonl:3"));
  EXPECT_TRUE(AnyWarning(s, "000005.png"));
  EXPECT_TRUE(AnyWarning(s, "000006.png"));
  EXPECT_TRUE(AnyWarning(s, "000007.png"));
  EXPECT_EQ(s.unknown_classes, std::vector<std::string>{"teapot"});
  EXPECT_TRUE(AnyWarning(s, "unknown object class 'teapot'"));
  // The target is still gated on its boxes, but gets no pose.
  EXPECT_GT(s.gated_frames, 0);
  EXPECT_EQ(s.keypoint_solves, 0);
}

TEST(HandoverStageInput, AMissingSessionIsBadInput) {
  const TempDir dir;
  try {
    RunHandover(dir / "nowhere", HandoverStageOptions());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_THAT(e.what(), HasSubstr("nowhere"));
  }
}

TEST(HandoverStageOptions, CheckNamesTheField) {
  HandoverStageOptions o;
  o.processing.gate.overlap_frames = 0;
  try {
    o.Check();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("overlap_frames"));
  }
}

// Live input: an image folder's frame pairs with the depth PNG of its stem, a video's or
// camera's frame with its number.
TEST(HandoverLiveDepth, PairsByStemOrFrameNumber) {
  StreamFrame frame;
  frame.index = 7;
  EXPECT_EQ(LiveDepthPath("/d", frame), std::filesystem::path("/d/000007.png"));
  frame.name = "/frames/cup_a.jpg";
  EXPECT_EQ(LiveDepthPath("/d", frame), std::filesystem::path("/d/cup_a.png"));
}

}  // namespace
}  // namespace hoikit
