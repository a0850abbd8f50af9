// What hoikit acquire prints: the progress line of a step and the summary's JSON.
#include "hoikit/report/acquire_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace hoikit {
namespace {

using ::testing::HasSubstr;

TEST(AcquireReport, AStepLineNamesStepAngleAndForces) {
  AcquireProgress p;
  p.event = AcquireProgress::Event::kStepDone;
  p.step = 3;
  p.steps = 20;
  p.angle_deg = 54;
  p.sensors = {"thumb", "index"};
  p.force_n = {4.0123, 1.377};
  p.retriggers = 1;
  p.step_seconds = 1.214;
  EXPECT_EQ(FormatAcquireProgress(p),
            "step 4/20: 54.0 deg, forces thumb 4.012 N, index 1.377 N, 1 retriggers (1.21 s)");
  p.event = AcquireProgress::Event::kMoving;
  EXPECT_EQ(FormatAcquireProgress(p), "step 4/20: rotating to 54.0 deg");
}

TEST(AcquireReport, TheJsonSummaryCountsEveryFaultAndTheTimePerStep) {
  AcquireSummary s;
  s.steps = 20;
  s.steps_captured = 10;
  s.steps_resumed = 10;
  s.complete = true;
  s.link.retries = 7;
  s.link.timeouts = 2;
  s.link.reconnects = 1;
  s.retriggers = 3;
  s.motion.seconds = 7.5;
  s.seconds_write = 1.0;
  const nlohmann::json json = AcquireJson(s);
  EXPECT_EQ(json["retries"], 7);
  EXPECT_EQ(json["timeouts"], 2);
  EXPECT_EQ(json["reconnects"], 1);
  EXPECT_EQ(json["retriggers"], 3);
  EXPECT_DOUBLE_EQ(json["seconds_per_step"]["motion"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(json["seconds_per_step"]["write"].get<double>(), 0.1);
  EXPECT_TRUE(json["complete"].get<bool>());
  EXPECT_THAT(s.BriefReport(), HasSubstr("20/20 steps"));
}

}  // namespace
}  // namespace hoikit
