#include "hoikit/io/calibration/marker_residuals_csv.h"

#include <gtest/gtest.h>

#include <limits>

#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using testing::ErrorMessage;
using testing::TempDir;
using testing::WriteText;

constexpr const char* kResidualsHeader =
    "camera,marker_id,observations,rejected,rms_px,max_px\n";

TEST(MarkerResidualsCsv, RoundTripIsExact) {
  TempDir dir;
  const std::vector<MarkerResidualsRow> rows = {
      {"cam0", {0, 20, 0, 0.1 / 3.0, 0.48}},
      {"cam0", {7, 19, 1, 0.35, 0.9000000000000001}},
      {"cam1", {7, 0, 3, 0.0, 0.0}}};
  const auto path = MarkerResidualsCsvPath(dir.path());
  EXPECT_EQ(path.filename(), "marker_residuals.csv");
  WriteMarkerResidualsCsv(path, rows);
  const std::vector<MarkerResidualsRow> read = ReadMarkerResidualsCsv(path);
  ASSERT_EQ(read.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(read[i].camera, rows[i].camera);
    EXPECT_EQ(read[i].marker.id, rows[i].marker.id);
    EXPECT_EQ(read[i].marker.observations, rows[i].marker.observations);
    EXPECT_EQ(read[i].marker.rejected, rows[i].marker.rejected);
    EXPECT_EQ(read[i].marker.rms_px, rows[i].marker.rms_px);  // exact ==
    EXPECT_EQ(read[i].marker.max_px, rows[i].marker.max_px);
  }
}

TEST(MarkerResidualsCsv, RefusesToWriteNonFiniteFigures) {
  TempDir dir;
  const auto path = dir / "r.csv";
  const std::vector<MarkerResidualsRow> rows = {
      {"cam0", {3, 2, 0, std::numeric_limits<double>::quiet_NaN(), 1.0}}};
  EXPECT_EQ(
      ErrorMessage([&] { WriteMarkerResidualsCsv(path, rows); }, ErrorKind::kInternal),
      path.string() +
          ": marker_id: refusing to write marker 3 of 'cam0': bad camera name, negative "
          "count or non-finite figure");
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(MarkerResidualsCsv, BadRowsNameFileLineAndColumn) {
  TempDir dir;
  const auto path = dir / "r.csv";
  const std::string p = path.string();
  const auto message = [&](const std::string& rows) {
    WriteText(path, std::string(kResidualsHeader) + rows);
    return ErrorMessage([&] { ReadMarkerResidualsCsv(path); });
  };
  EXPECT_EQ(message("cam0,-1,2,0,0.1,0.2\n"),
            p + ":2: marker_id: marker ids are non-negative");
  EXPECT_EQ(message("cam0,1,2,-3,0.1,0.2\n"), p + ":2: rejected: counts are non-negative");
  EXPECT_EQ(message("cam0,1,2,0,0.3,0.2\n"),
            p + ":2: max_px: the largest error is below the RMS");
  EXPECT_EQ(message("cam0,1,0,2,0.3,0.4\n"),
            p + ":2: rms_px: a marker without observations has no residual");
  EXPECT_EQ(message("cam0,1,2,0,nan,0.2\n").find(p + ":2: rms_px:"), 0u);
  EXPECT_EQ(message("cam0,1,2,0,0.1,0.2\ncam0,1,3,0,0.1,0.2\n").find(p + ":3: marker_id:"),
            0u);
  WriteText(path, "camera,marker_id,observations\ncam0,1,2\n");
  EXPECT_EQ(ErrorMessage([&] { ReadMarkerResidualsCsv(path); }).find(p + ":1:"), 0u);
}

}  // namespace
}  // namespace hoikit
