#include "hoikit/markers/calibration_board.h"

#include <gtest/gtest.h>

#include <opencv2/aruco/charuco.hpp>

#include "hoikit/core/error.h"
#include "hoikit/markers/aruco_dictionary.h"

namespace hoikit {
namespace {

void ExpectUsageError(const std::string& spec, const std::string& words) {
  try {
    CalibrationBoard::Parse(spec);
    ADD_FAILURE() << "accepted '" << spec << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUsage) << spec;
    EXPECT_NE(e.message().find(words), std::string::npos) << e.message();
  }
}

// hoikit's ChArUco layout is OpenCV 4.6's own: the same marker corners, ids and inner
// corners as cv::aruco::CharucoBoard::create.
TEST(CharucoBoard, LayoutIsOpenCvs) {
  for (const auto& [cols, rows] : {std::pair{9, 7}, std::pair{4, 3}, std::pair{5, 6}}) {
    const CharucoBoard board{cols, rows, 0.06, 0.045, "DICT_6X6_1000", false};
    const auto cv_board = cv::aruco::CharucoBoard::create(
        cols, rows, 0.06f, 0.045f,
        cv::aruco::getPredefinedDictionary(ArucoDictionaryId(board.dictionary)));
    ASSERT_EQ(static_cast<int>(cv_board->ids.size()), board.NumMarkers());
    for (std::size_t m = 0; m < cv_board->ids.size(); ++m) {
      const auto corners = board.MarkerCorners(cv_board->ids[m]);
      for (int k = 0; k < 4; ++k) {
        const cv::Point3f p = cv_board->objPoints[m][k];
        EXPECT_NEAR((corners[k] - Eigen::Vector3d(p.x, p.y, p.z)).norm(), 0.0, 1e-6);
      }
    }
    ASSERT_EQ(static_cast<int>(cv_board->chessboardCorners.size()), board.NumCorners());
    for (int i = 0; i < board.NumCorners(); ++i) {
      const cv::Point3f p = cv_board->chessboardCorners[i];
      EXPECT_NEAR((board.CornerInBoard(i) - Eigen::Vector3d(p.x, p.y, p.z)).norm(), 0.0,
                  1e-6);
    }
    EXPECT_TRUE(board.IsBlack(0, 0));
  }
}

TEST(CharucoBoard, LegacyLayoutStartsWhiteForEvenRows) {
  const CharucoBoard legacy{5, 4, 0.05, 0.035, "DICT_4X4_50", true};
  EXPECT_FALSE(legacy.IsBlack(0, 0));
  EXPECT_EQ(legacy.NumMarkers(), 10);
  int x = -1, y = -1;
  ASSERT_TRUE(legacy.MarkerSquare(0, &x, &y));
  EXPECT_EQ(x, 0);
  EXPECT_EQ(y, 0);
  ASSERT_TRUE(legacy.MarkerSquare(3, &x, &y));  // row 0 holds x = 0, 2, 4
  EXPECT_EQ(x, 1);
  EXPECT_EQ(y, 1);
  // Odd rows: the legacy board is the current one.
  const CharucoBoard odd{5, 5, 0.05, 0.035, "DICT_4X4_50", true};
  EXPECT_TRUE(odd.IsBlack(0, 0));
}

// Kalibr's numbering: a 2cols x 2rows grid of corners from the bottom-left, tag k's
// corners at base, base+1, base+2cols+1, base+2cols.
TEST(AprilGrid, CornersAreKalibrs) {
  const AprilGrid grid{3, 2, 0.1, 0.25};
  EXPECT_EQ(grid.NumCorners(), 24);
  EXPECT_TRUE(grid.CornerInBoard(0).isApprox(Eigen::Vector3d(0, 0, 0)));
  EXPECT_NEAR((grid.CornerInBoard(1) - Eigen::Vector3d(0.1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((grid.CornerInBoard(2) - Eigen::Vector3d(0.125, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((grid.CornerInBoard(6) - Eigen::Vector3d(0, 0.1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((grid.CornerInBoard(23) - Eigen::Vector3d(0.35, 0.225, 0)).norm(), 0, 1e-12);
  // Tag 4 = column 1, row 1: OpenCV order top-left, top-right, bottom-right, bottom-left.
  const std::array<int, 4> ids = grid.TagCornerIds(4);
  EXPECT_EQ(ids, (std::array<int, 4>{20, 21, 15, 14}));
  EXPECT_NEAR(grid.CornerInBoard(ids[0]).y() - grid.CornerInBoard(ids[3]).y(), 0.1, 1e-12);
}

TEST(CalibrationBoard, ParsesEveryKindAndPrintsItBack) {
  for (const char* spec :
       {"chessboard:9x6:0.025", "charuco:9x7:0.06:0.045:DICT_6X6_1000",
        "charuco:6x4:0.04:0.03:DICT_4X4_50:legacy", "aprilgrid:6x6:0.088:0.3"}) {
    EXPECT_EQ(CalibrationBoard::Parse(spec).ToString(), spec);
  }
  const CalibrationBoard charuco = CalibrationBoard::Parse("charuco:9x7:0.06:0.045:DICT_6X6_1000");
  EXPECT_EQ(charuco.kind(), BoardKind::kCharuco);
  EXPECT_EQ(charuco.NumCorners(), 48);
  EXPECT_TRUE(charuco.AllowsPartialViews());
  EXPECT_FALSE(CalibrationBoard(Chessboard{}).AllowsPartialViews());
}

TEST(CalibrationBoard, BadSpecsNameTheMistake) {
  ExpectUsageError("charuco:12x12:0.05:0.04:DICT_4X4_50", "has 50 markers");
  ExpectUsageError("charuco:9x7:0.06:0.06:DICT_6X6_1000", "smaller than the square");
  ExpectUsageError("charuco:9x7:0.06:0.045:DICT_9X9_1", "unknown ArUco dictionary");
  ExpectUsageError("charuco:9x7:0.06:0.045", "invalid board");
  ExpectUsageError("aprilgrid:30x20:0.02:0.3", "tag36h11 has 587");
  ExpectUsageError("aprilgrid:6x6:0.088:1.5", "spacing");
  ExpectUsageError("circles:4x11:0.02", "unknown kind");
  CharucoBoard board;
  board.marker_m = 0.07;
  try {
    board.Check();
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_EQ(e.where().field, "board.marker_m");
  }
}

}  // namespace
}  // namespace hoikit
