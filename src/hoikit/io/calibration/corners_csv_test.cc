#include "hoikit/io/calibration/corners_csv.h"

#include <gtest/gtest.h>

#include <limits>

#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using testing::ErrorMessage;
using testing::TempDir;
using testing::WriteText;

TEST(CornersCsv, MarkerCornersRoundTripExactly) {
  TempDir dir;
  const std::vector<MarkerCornerPx> corners = {{5, 0, {100.25 / 3.0, 200.0 / 7.0}},
                                               {5, 3, {-0.5, 1079.4999999}},
                                               {70, 2, {1e-3, 3}}};
  WriteMarkerCornersCsv(dir / "c.csv", corners);
  const auto read = ReadMarkerCornersCsv(dir / "c.csv");
  ASSERT_EQ(read.size(), corners.size());
  for (std::size_t i = 0; i < corners.size(); ++i) {
    EXPECT_EQ(read[i].id, corners[i].id);
    EXPECT_EQ(read[i].corner, corners[i].corner);
    EXPECT_EQ(read[i].pixel, corners[i].pixel);
  }
}

TEST(CornersCsv, BoardCornersRoundTripExactly) {
  TempDir dir;
  std::vector<BoardCornerPx> corners;
  for (int i = 0; i < 54; ++i) corners.push_back({i, {i / 3.0, i * 1.1}});
  WriteBoardCornersCsv(dir / "b.csv", corners);
  const auto read = ReadBoardCornersCsv(dir / "b.csv");
  ASSERT_EQ(read.size(), 54u);
  for (int i = 0; i < 54; ++i) EXPECT_EQ(read[i].pixel, corners[i].pixel);
}

TEST(CornersCsv, BadValuesNameFileLineAndField) {
  TempDir dir;
  const auto path = dir / "c.csv";
  WriteText(path, "id,corner,x,y\n1,0,1,2\n1,4,1,2\n");
  EXPECT_EQ(ErrorMessage([&] { ReadMarkerCornersCsv(path); }),
            path.string() + ":3: corner: corner must be 0..3 (TL, TR, BR, BL)");
  std::vector<BoardCornerPx> bad = {{0, {std::numeric_limits<double>::quiet_NaN(), 0}}};
  EXPECT_NE(ErrorMessage([&] { WriteBoardCornersCsv(path, bad); }, ErrorKind::kInternal)
                .find("non-finite"),
            std::string::npos);
}

}  // namespace
}  // namespace hoikit
