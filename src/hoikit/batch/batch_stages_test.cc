#include "hoikit/batch/batch_stages.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hoikit/testing/errors.h"

namespace hoikit {
namespace {

using ::testing::HasSubstr;

TEST(BatchStages, ParsesAListInTheOrderGiven) {
  const std::vector<const BatchStage*> stages = ParseBatchStages("track,hands-fit,calibrate");
  ASSERT_EQ(stages.size(), 3u);
  EXPECT_EQ(stages[0]->name, "track");
  EXPECT_THAT(stages[1]->words, ::testing::ElementsAre("hands", "fit"));
  EXPECT_EQ(JoinStageNames(stages), "track,hands-fit,calibrate");
}

TEST(BatchStages, RefusesUnknownRepeatedAndEmptyNames) {
  EXPECT_THAT(testing::ErrorMessage([] { ParseBatchStages("calibrate,trak"); },
                                    ErrorKind::kUsage),
              HasSubstr("unknown stage \"trak\" in \"calibrate,trak\"; the stages are calibrate, "));
  EXPECT_THAT(testing::ErrorMessage([] { ParseBatchStages("run,run"); }, ErrorKind::kUsage),
              HasSubstr("listed twice"));
  EXPECT_THAT(testing::ErrorMessage([] { ParseBatchStages(""); }, ErrorKind::kUsage),
              HasSubstr("unknown stage \"\""));
  EXPECT_THAT(testing::ErrorMessage([] { ParseBatchStages("run,"); }, ErrorKind::kUsage),
              HasSubstr("unknown stage \"\""));
}

}  // namespace
}  // namespace hoikit
