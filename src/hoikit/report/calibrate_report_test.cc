// A stereo calibration's rig file, table and JSON show one set of intrinsics, with
// that set's statistics: the rig file is read back and compared with what
// `hoikit calibrate --images ... --json` and the table print.
#include "hoikit/report/calibrate_report.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/testing/rendered_board.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;

std::string PrintedTable(const CalibrateImagesSummary& summary) {
  char* buffer = nullptr;
  std::size_t size = 0;
  FILE* out = open_memstream(&buffer, &size);
  FILE* err = std::tmpfile();
  PrintCalibrateImagesReport(summary, false, out, err);
  std::fclose(out);
  std::fclose(err);
  std::string text(buffer, size);
  std::free(buffer);
  return text;
}

TEST(CalibrateImagesReport, RigFileTableAndJsonShowTheSameIntrinsics) {
  const testing::TempDir temp;
  const Chessboard board{7, 5, 0.03};
  testing::WriteBoardViews(temp / "left", board, 8, 0);
  testing::WriteBoardViews(temp / "right", board, 8, 1);
  const fs::path out = temp / "rig.yaml";
  const CalibrateImagesSummary summary = CalibrateImageFolders(
      {{"left", temp / "left"}, {"right", temp / "right"}}, board, out, {});
  ASSERT_TRUE(summary.Complete()) << summary.BriefReport();
  ASSERT_TRUE(summary.wrote_out);

  const RigFile file = ReadRigYaml(out);
  const nlohmann::json json = CalibrateImagesJson(summary);
  const std::string table = PrintedTable(summary);
  ASSERT_EQ(file.rig.cameras.size(), 2u);
  for (const RigCamera& camera : file.rig.cameras) {
    SCOPED_TRACE(camera.name);
    const nlohmann::json& printed = json.at("cameras").at(camera.name);
    EXPECT_EQ(printed.at("intrinsics"), "joint");
    // The file's values are the printed ones (17 significant digits both ways).
    EXPECT_DOUBLE_EQ(camera.camera.fx(), printed.at("fx").get<double>());
    EXPECT_DOUBLE_EQ(camera.camera.fy(), printed.at("fy").get<double>());
    EXPECT_DOUBLE_EQ(camera.camera.cx(), printed.at("cx").get<double>());
    EXPECT_DOUBLE_EQ(camera.camera.cy(), printed.at("cy").get<double>());
    const std::vector<double> dist = camera.camera.Distortion();
    ASSERT_EQ(printed.at("dist").size(), dist.size());
    for (std::size_t i = 0; i < dist.size(); ++i) {
      EXPECT_DOUBLE_EQ(dist[i], printed.at("dist")[i].get<double>());
    }
    // ... and so are its statistics.
    const CalibrationStats& stats = file.calibration.at(camera.name);
    EXPECT_DOUBLE_EQ(stats.reprojection.rms_px, printed.at("rms_px").get<double>());
    EXPECT_EQ(stats.views_used, printed.at("views_used").get<int>());
    EXPECT_DOUBLE_EQ(stats.reprojection.rms_px, file.locate.at(camera.name).rms_px);
    // The table's row shows them too.
    char row[96];
    std::snprintf(row, sizeof(row), "%9.3f %9.3f %8.3f %8.3f", camera.camera.fx(),
                  camera.camera.fy(), camera.camera.cx(), camera.camera.cy());
    EXPECT_NE(table.find(row), std::string::npos) << row << "\n" << table;
    // The camera calibrated alone is a different set, reported as such.
    EXPECT_NE(printed.at("alone").at("fx").get<double>(), camera.camera.fx());
  }
  // The rig's extrinsics fit these intrinsics: the rendered 60 mm baseline.
  EXPECT_NEAR(json.at("extrinsics").at("right").at("baseline_m").get<double>(), 0.06,
              1e-3);
}

}  // namespace
}  // namespace hoikit
