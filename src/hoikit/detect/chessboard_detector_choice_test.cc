// The per-camera detector choice on outcomes as DetectChessboardOutcome reports them:
// a camera switches to SB after max_classic_misses boards that classic missed and SB
// found, views without a board do not count, and only kAuto ever switches. (The
// stage test CalibrateStageTest.ACameraWhoseClassicSearchFailsSwitchesToSb runs it on
// rendered views against the true intrinsics.)
#include "hoikit/detect/chessboard_detector_choice.h"

#include <gtest/gtest.h>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

ChessboardOutcome FoundBy(ChessboardDetector detector, bool classic_tried) {
  ChessboardOutcome outcome;
  outcome.found_by = detector;
  outcome.classic_tried = classic_tried;
  return outcome;
}

ChessboardOutcome NotFound(bool classic_tried) {
  ChessboardOutcome outcome;
  outcome.classic_tried = classic_tried;
  return outcome;
}

TEST(ChessboardDetectorChoice, SwitchesToSbAfterTheAllowedClassicMisses) {
  ChessboardChoiceOptions options;
  options.max_classic_misses = 2;
  options.batch_size = 3;
  ChessboardDetectorChoice choice(ChessboardDetector::kAuto, options);
  EXPECT_EQ(choice.Current(), ChessboardDetector::kAuto);
  EXPECT_EQ(choice.NextBatch(10), 3u);
  EXPECT_EQ(choice.NextBatch(2), 2u);
  choice.Record(FoundBy(ChessboardDetector::kSectorBased, true));  // a miss
  EXPECT_FALSE(choice.Switched());
  choice.Record(FoundBy(ChessboardDetector::kClassic, true));
  choice.Record(FoundBy(ChessboardDetector::kSectorBased, true));  // the second
  EXPECT_TRUE(choice.Switched());
  EXPECT_EQ(choice.Current(), ChessboardDetector::kSectorBased);
  EXPECT_EQ(choice.classic_misses(), 2);
  EXPECT_EQ(choice.NextBatch(10), 10u);  // the rest at once
  choice.Record(FoundBy(ChessboardDetector::kSectorBased, false));
  EXPECT_EQ(choice.classic_misses(), 2);
}

TEST(ChessboardDetectorChoice, StaysClassicFirstWhenClassicFindsTheBoards) {
  ChessboardDetectorChoice choice(ChessboardDetector::kAuto, ChessboardChoiceOptions());
  for (int i = 0; i < 40; ++i) {
    choice.Record(FoundBy(ChessboardDetector::kClassic, true));
    // Cut boards and empty views fail both detectors: no reason to switch.
    choice.Record(NotFound(true));
  }
  EXPECT_FALSE(choice.Switched());
  EXPECT_EQ(choice.Current(), ChessboardDetector::kAuto);
  EXPECT_EQ(choice.classic_misses(), 0);
}

TEST(ChessboardDetectorChoice, AFixedDetectorNeverSwitches) {
  for (const ChessboardDetector fixed :
       {ChessboardDetector::kClassic, ChessboardDetector::kSectorBased}) {
    ChessboardDetectorChoice choice(fixed, ChessboardChoiceOptions());
    EXPECT_EQ(choice.NextBatch(7), 7u);
    for (int i = 0; i < 5; ++i) choice.Record(FoundBy(ChessboardDetector::kSectorBased, true));
    EXPECT_EQ(choice.Current(), fixed);
    EXPECT_FALSE(choice.Switched());
  }
}

TEST(ChessboardDetectorChoice, ChecksItsOptions) {
  ChessboardChoiceOptions options;
  options.max_classic_misses = 0;
  EXPECT_THROW(options.Check(), Error);
  options = ChessboardChoiceOptions();
  options.batch_size = 0;
  EXPECT_THROW(ChessboardDetectorChoice(ChessboardDetector::kAuto, options), Error);
}

}  // namespace
}  // namespace hoikit
