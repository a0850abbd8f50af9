// Printable boards at true size: the SVG's page is the pattern plus its margins in
// millimetres, the PNG has the pixels and the pHYs resolution --dpi asks for, and
// the ink falls where the board's layout puts it.
#include "hoikit/io/calibration/board_print.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "hoikit/io/base/whole_file.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

TEST(BoardPrint, SvgIsTrueSize) {
  const testing::TempDir temp;
  const BoardDrawing drawing = DrawBoard(CalibrationBoard::Parse("charuco:9x7:0.06:0.045:DICT_6X6_1000"));
  EXPECT_DOUBLE_EQ(drawing.width_m, 0.54);
  BoardPrintOptions options;
  options.margin_m = 0.01;
  WriteBoardSvg(temp.path() / "b.svg", drawing, options);
  const std::string svg = ReadWholeFile(temp.path() / "b.svg");
  EXPECT_NE(svg.find("width=\"560.0000mm\""), std::string::npos);
  EXPECT_NE(svg.find("height=\"440.0000mm\""), std::string::npos);
  // The top-left square is black: a 60 mm rect at the margin.
  EXPECT_NE(svg.find("<rect x=\"10.0000\" y=\"10.0000\" width=\"60.0000\" height=\"60.0000\"/>"),
            std::string::npos);
}

TEST(BoardPrint, PngHasItsResolutionAndInk) {
  const testing::TempDir temp;
  const AprilGrid grid{6, 6, 0.088, 0.3, 2};
  const BoardDrawing drawing = DrawBoard(grid);
  BoardPrintOptions options;
  options.dpi = 100;
  options.margin_m = 0.0254;  // one inch: 100 px
  const cv::Size size = WriteBoardPng(temp.path() / "g.png", drawing, options);
  const cv::Mat image = cv::imread((temp.path() / "g.png").string(), cv::IMREAD_GRAYSCALE);
  ASSERT_EQ(image.size(), size);
  EXPECT_NEAR(image.cols, (drawing.width_m / 0.0254 + 2) * 100, 1.0);
  const std::string bytes = ReadWholeFile(temp.path() / "g.png");
  const std::size_t phys = bytes.find("pHYs");
  ASSERT_NE(phys, std::string::npos);
  const auto u32 = [&](std::size_t at) {
    return (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at])) << 24) |
           (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
           (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
           static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 3]));
  };
  EXPECT_EQ(u32(phys + 4), 3937u);  // 100 dpi in dots per metre
  // The margin is paper, the corner square at the top-left of the pattern is ink, and
  // the tags' two-cell black border just inside tag 30's top-left corner is ink too.
  EXPECT_EQ(image.at<std::uint8_t>(50, 50), 255);
  const double s = 0.3 * 0.088;
  const auto px = [&](double metres) { return static_cast<int>(100 + metres / 0.0254 * 100); };
  EXPECT_EQ(image.at<std::uint8_t>(px(s / 2), px(s / 2)), 0);
  EXPECT_EQ(image.at<std::uint8_t>(px(s + 0.01), px(s + 0.01)), 0);
}

}  // namespace
}  // namespace hoikit
