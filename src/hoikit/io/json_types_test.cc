// The JSON readers of io/ on values of the wrong type or out of range: each is bad
// input naming the file and the key (seed-independent; docs/formats.md).
#include <gtest/gtest.h>

#include <fstream>

#include "hoikit/core/error.h"
#include "hoikit/io/ranging/ranging_calibration_json.h"
#include "hoikit/io/tracking/track_summary_json.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

std::string Calibration(const std::string& frames, const std::string& degree) {
  return R"({"format": "hoikit-ranging-calibration", "version": 1,
  "subject": {"side": "left", "distance_m": 0.4, "frames": )" +
         frames + R"(, "sigma_m": 0.05, "mu_m": 0.07, "eta_m": 0.08,
    "palm_layout_m": [[0,0,0],[0,0,0],[0,0,0],[0,0,0],[0,0,0]]},
  "paper": {"population_m": [0.06, 0.08, 0.09], "alpha_rad": 0.1, "beta_rad": 0.2,
    "snn": {"degree": )" +
         degree + R"(, "coefficients": [0.5, 0.25], "centre": 0, "half_range": 1,
      "x_min": 0, "x_max": 1, "domain_margin": 0, "rmse": 0, "cv_rmse": 0,
      "cv_rmse_by_degree": [0]},
    "snn_rel_sigma": 0, "triangle_rel_sigma": 0, "camera_pose_rel_sigma": 0,
    "confidence_exponent": 1}})";
}

TEST(JsonTypes, RangingCalibrationCountsAreIntegersInRange) {
  EXPECT_EQ(ParseRangingCalibration(Calibration("10", "1"), "c.json").subject->frames, 10);
  // 1e300 frames or degree 2^31 - 1 once overflowed an int (undefined behaviour).
  for (const auto& [frames, degree, key] :
       {std::tuple{"1e300", "1", "subject.frames"}, std::tuple{"-3", "1", "subject.frames"},
        std::tuple{"2.5", "1", "subject.frames"}, std::tuple{"10", "2147483647", "degree"},
        std::tuple{"10", "\"1\"", "paper.snn.degree"}}) {
    const std::string message = testing::ErrorMessage(
        [&] { ParseRangingCalibration(Calibration(frames, degree), "c.json"); });
    EXPECT_NE(message.find("c.json"), std::string::npos) << message;
    EXPECT_NE(message.find(key), std::string::npos) << message;
  }
}

TEST(JsonTypes, TrackSummaryFiguresMustBeNumbers) {
  const testing::TempDir dir;
  const auto path = dir / "track_summary.json";
  std::ofstream(path) << R"({"object": {"reproj_mean_px": "0.1"}})";
  std::string message = testing::ErrorMessage([&] { ReadTrackSummaryReprojection(path); });
  EXPECT_NE(message.find("track_summary.json"), std::string::npos) << message;
  EXPECT_NE(message.find("object.reproj_mean_px"), std::string::npos) << message;
  std::ofstream(path) << R"({"fingertips": {"thumb": {"reproj_mean_px": [1]}}})";
  message = testing::ErrorMessage([&] { ReadTrackSummaryReprojection(path); });
  EXPECT_NE(message.find("fingertips.thumb.reproj_mean_px"), std::string::npos) << message;
  std::ofstream(path) << R"({"object": {"reproj_mean_px": 1e999}})";
  message = testing::ErrorMessage([&] { ReadTrackSummaryReprojection(path); });
  EXPECT_NE(message.find("track_summary.json"), std::string::npos) << message;
}

}  // namespace
}  // namespace hoikit
