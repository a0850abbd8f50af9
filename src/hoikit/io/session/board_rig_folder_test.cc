#include "hoikit/io/session/board_rig_folder.h"

#include <gtest/gtest.h>

#include "hoikit/io/calibration/board_visibility_csv.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using testing::ErrorMessage;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

TEST(BoardRigFolder, DescriptionRoundTrip) {
  TempDir dir;
  BoardRigDescription d;
  d.source = "hoikit simulate board-rig --seed 18446744073709551615";
  d.seed = 18446744073709551615ULL;  // 64 bits survive (stored as text)
  d.board = Chessboard{9, 6, 0.03};
  d.board_margin_m = 0.02;
  d.cameras = {"cam0", "cam1"};
  d.image_width = 640;
  d.image_height = 360;
  d.moments = 14;
  const BoardRigFolder folder(dir.path());
  WriteBoardRigDescription(folder.Description(), d);
  EXPECT_NE(ReadText(folder.Description())
                .find("hoikit calibrate --images cam0=DIR/images/cam0 --images "
                      "cam1=DIR/images/cam1 --board chessboard:9x6:0.03"),
            std::string::npos);
  const BoardRigDescription read = ReadBoardRigDescription(folder.Description());
  EXPECT_EQ(read.source, d.source);
  EXPECT_EQ(read.seed, d.seed);
  EXPECT_EQ(read.board.ToString(), d.board.ToString());
  EXPECT_EQ(read.board_margin_m, d.board_margin_m);
  EXPECT_EQ(read.cameras, d.cameras);
  EXPECT_EQ(read.moments, 14);
  EXPECT_EQ(folder.Image("cam1", 7), dir.path() / "images" / "cam1" / "007.png");
  EXPECT_EQ(folder.TrueCorners("cam0", 12),
            dir.path() / "ground_truth" / "calib" / "cam0" / "012.csv");
}

TEST(BoardRigFolder, BadDescriptionNamesTheKey) {
  TempDir dir;
  const auto path = dir / "board_rig.yaml";
  WriteText(path,
            "%YAML:1.0\n---\nseed: \"1\"\nboard: \"chessboard:9x6:0.03\"\n"
            "board_margin_m: 0.02\ncamera_names: [ cam0, cam0 ]\nimage_width: 64\n"
            "image_height: 64\nmoments: 3\n");
  EXPECT_NE(ErrorMessage([&] {
              ReadBoardRigDescription(path);
            }).find("camera_names: camera 'cam0' appears twice"),
            std::string::npos);
  WriteText(path, "%YAML:1.0\n---\nseed: \"-1\"\n");
  EXPECT_NE(ErrorMessage([&] { ReadBoardRigDescription(path); }).find("seed: expected"),
            std::string::npos);
}

TEST(BoardVisibilityCsv, RoundTripAndBadRows) {
  TempDir dir;
  const auto path = dir / "visibility.csv";
  const std::vector<BoardVisibilityRow> rows = {{0, "cam0", "", 54, true},
                                                {0, "cam1", "", 12, false},
                                                {1, "cam0", "cam1", 0, false}};
  WriteBoardVisibilityCsv(path, rows);
  const std::vector<BoardVisibilityRow> read = ReadBoardVisibilityCsv(path);
  ASSERT_EQ(read.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(read[i].moment, rows[i].moment);
    EXPECT_EQ(read[i].camera, rows[i].camera);
    EXPECT_EQ(read[i].target, rows[i].target);
    EXPECT_EQ(read[i].corners_visible, rows[i].corners_visible);
    EXPECT_EQ(read[i].full_view, rows[i].full_view);
  }
  const std::string p = path.string();
  WriteText(
      path,
      "moment,camera,target,corners_visible,full_view\n000,cam0,,5,1\n000,cam0,,5,2\n");
  EXPECT_EQ(ErrorMessage([&] { ReadBoardVisibilityCsv(path); }),
            p + ":3: full_view: expected 0 or 1");
  WriteText(
      path,
      "moment,camera,target,corners_visible,full_view\n000,cam0,,5,1\n000,cam0,,5,0\n");
  EXPECT_EQ(ErrorMessage([&] { ReadBoardVisibilityCsv(path); }),
            p + ":3: moment: moment 0 of cam0 given twice (first on line 2)");
}

}  // namespace
}  // namespace hoikit
