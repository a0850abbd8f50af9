// The reports' building blocks on small hand-made summaries: undefined numbers, the
// shortened lists, the compare table's missing values and the --images JSON keys.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "hoikit/report/calibrate_report.h"
#include "hoikit/report/compare_report.h"
#include "hoikit/report/report_values.h"
#include "hoikit/report/run_report.h"

namespace hoikit {
namespace {

// What `print` writes to a FILE*.
template <typename Print>
std::string Printed(Print print) {
  char* buffer = nullptr;
  std::size_t size = 0;
  FILE* out = open_memstream(&buffer, &size);
  print(out);
  std::fclose(out);
  std::string text(buffer, size);
  std::free(buffer);
  return text;
}

TEST(ReportValues, UndefinedNumbersAreNull) {
  EXPECT_TRUE(JsonNumberOrNull(std::nan("")).is_null());
  EXPECT_TRUE(JsonNumberOrNull(INFINITY).is_null());
  EXPECT_EQ(JsonNumberOrNull(0.5), 0.5);
}

TEST(ReportValues, ShortensLongLists) {
  EXPECT_EQ(JoinShortened({"a", "b"}), "a, b");
  EXPECT_EQ(JoinShortened({"a", "b", "c"}, 2), "a, b, ... (3 in all)");
  EXPECT_EQ(RowMajorJson(Eigen::Matrix4d::Identity()).size(), 16u);
}

TEST(CompareReport, ShowsADashWhereACameraHasNoResult) {
  CompareSummary summary;
  summary.cameras.emplace_back().name = "left";
  const std::string text = Printed([&](FILE* out) { PrintCompare(summary, out); });
  EXPECT_NE(text.find("left"), std::string::npos) << text;
  EXPECT_NE(text.find(" - "), std::string::npos) << text;
  const nlohmann::json json = CompareJson(summary, {{"compare", 1.0}});
  EXPECT_TRUE(json["cameras"]["left"]["rot_err_deg"].is_null());
  EXPECT_EQ(json["timing_s"]["compare"], 1.0);
  EXPECT_FALSE(json.contains("object"));  // not tracked
}

TEST(CalibrateReport, ImagesJsonHasTheExtrinsicsOnlyWithARig) {
  CalibrateImagesSummary summary;
  summary.calibration.cameras.resize(2);
  summary.has_board_rig = true;
  EXPECT_FALSE(CalibrateImagesJson(summary).contains("extrinsics"));
  summary.board_rig.ok = true;
  summary.board_rig.moments_matched_by = MomentMatch::kFileName;
  const nlohmann::json json = CalibrateImagesJson(summary);
  EXPECT_TRUE(json.contains("extrinsics"));
  EXPECT_EQ(json["moments_matched_by"], "file name");
}

TEST(RunReport, LeavesOutTheTrackWhenItDidNotRun) {
  RunSummary summary;
  summary.seconds = 2.5;
  const nlohmann::json json = RunJson(summary);
  EXPECT_FALSE(json.contains("track"));
  EXPECT_EQ(json["timing_s"]["total"], 2.5);
  const std::string text = Printed([&](FILE* out) { PrintRun(summary, out); });
  EXPECT_EQ(text.find("Tracking with"), std::string::npos);
  EXPECT_NE(text.find("run: 2.50 s"), std::string::npos) << text;
}

}  // namespace
}  // namespace hoikit
