#include "hoikit/markers/chessboard.h"

#include <gtest/gtest.h>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

TEST(Chessboard, CornersRowByRow) {
  const Chessboard board{4, 3, 0.02};
  EXPECT_EQ(board.NumCorners(), 12);
  EXPECT_TRUE(board.CornerInBoard(0).isApprox(Eigen::Vector3d(0, 0, 0)));
  EXPECT_TRUE(board.CornerInBoard(3).isApprox(Eigen::Vector3d(0.06, 0, 0)));
  EXPECT_TRUE(board.CornerInBoard(5).isApprox(Eigen::Vector3d(0.02, 0.02, 0)));
  EXPECT_TRUE(board.CornerInBoard(11).isApprox(Eigen::Vector3d(0.06, 0.04, 0)));
}

TEST(Chessboard, ParseAndPrintRoundTrip) {
  const Chessboard board = Chessboard::Parse("chessboard:9x6:0.025");
  EXPECT_EQ(board.cols, 9);
  EXPECT_EQ(board.rows, 6);
  EXPECT_EQ(board.square_m, 0.025);
  EXPECT_EQ(board.ToString(), "chessboard:9x6:0.025");
  const Chessboard odd{11, 8, 0.1 + 0.2};
  EXPECT_EQ(Chessboard::Parse(odd.ToString()).square_m, odd.square_m);
}

TEST(Chessboard, ParseRefusesMalformedText) {
  for (const char* text :
       {"", "chessboard", "chessboard:9x6", "chessboard:9x:0.02", "chessboard:9x6:-1",
        "chessboard:9x6:nan", "chessboard:1x6:0.02", "charuco:9x6:0.02",
        "chessboard:9*6:0.02", "chessboard:9x6:0.02m"}) {
    try {
      Chessboard::Parse(text);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kUsage);
      EXPECT_NE(e.hint().find("COLSxROWS"), std::string::npos);
    }
  }
}

TEST(Chessboard, CheckRefusesDegenerateBoards) {
  EXPECT_NO_THROW((Chessboard{9, 6, 0.02}.Check()));
  EXPECT_THROW((Chessboard{1, 6, 0.02}.Check()), Error);
  EXPECT_THROW((Chessboard{9, 6, 0.0}.Check()), Error);
}

}  // namespace
}  // namespace hoikit
