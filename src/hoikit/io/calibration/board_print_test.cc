// Printable boards at true size: the SVG's page is the pattern plus its margins in
// millimetres, the PDF's in points, the PNG has the pixels and the pHYs resolution
// --dpi asks for, and the ink falls where the board's layout puts it.
#include "hoikit/io/calibration/board_print.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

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

// The PDF's page and rectangles read back from its text (no PDF library here): the
// cross-reference table points at every object, the MediaBox is the page in points,
// and the filled rectangles, turned back into metres, rasterise to the very pixels of
// the PNG of the same board.
class BoardPdf : public ::testing::TestWithParam<const char*> {};

TEST_P(BoardPdf, IsTrueSizeAndHasThePngsCells) {
  const testing::TempDir temp;
  const BoardDrawing drawing = DrawBoard(CalibrationBoard::Parse(GetParam()));
  BoardPrintOptions options;
  options.margin_m = 0.01;
  options.dpi = 150;
  options.caption = std::string(GetParam()) + " (a \\ b)";
  WriteBoardPdf(temp.path() / "b.pdf", drawing, options);
  const std::string pdf = ReadWholeFile(temp.path() / "b.pdf");
  ASSERT_EQ(pdf.rfind("%PDF-1.4\n", 0), 0u);
  // startxref -> the xref table -> each "N 0 obj".
  const std::size_t startxref = pdf.rfind("startxref\n");
  ASSERT_NE(startxref, std::string::npos);
  const std::size_t xref = std::stoul(pdf.substr(startxref + 10));
  ASSERT_EQ(pdf.compare(xref, 5, "xref\n"), 0);
  for (int object = 1; object <= 6; ++object) {
    const std::size_t entry = xref + 9 + 20 * object;  // "xref\n0 7\n" + 20-byte entries
    const std::size_t offset = std::stoul(pdf.substr(entry, 10));
    const std::string header = std::to_string(object) + " 0 obj\n";
    EXPECT_EQ(pdf.compare(offset, header.size(), header), 0) << object;
  }
  // The page: pattern + margins (+ 6 mm of caption) in points.
  constexpr double kPt = 72.0 / 0.0254;
  double page_w = 0, page_h = 0;
  ASSERT_EQ(std::sscanf(pdf.c_str() + pdf.find("/MediaBox [0 0 "), "/MediaBox [0 0 %lf %lf",
                        &page_w, &page_h),
            2);
  EXPECT_NEAR(page_w, (drawing.width_m + 0.02) * kPt, 1e-4);
  EXPECT_NEAR(page_h, (drawing.height_m + 0.026) * kPt, 1e-4);
  EXPECT_NE(pdf.find("/Title (" + std::string(GetParam()) + " \\(a \\\\ b\\))"),
            std::string::npos);
  // The content stream: its /Length, then one "x y w h re" per black rectangle.
  const std::size_t length_at = pdf.find("/Length ");
  const std::size_t begin = pdf.find("stream\n", length_at) + 7;
  const std::size_t end = pdf.find("endstream", begin);
  EXPECT_EQ(std::stoul(pdf.substr(length_at + 8)), end - begin);
  BoardDrawing read;
  read.width_m = drawing.width_m;
  read.height_m = drawing.height_m;
  std::istringstream lines(pdf.substr(begin, end - begin));
  for (std::string line; std::getline(lines, line);) {
    PrintedRect r;
    char op[3] = {};
    if (std::sscanf(line.c_str(), "%lf %lf %lf %lf %2s", &r.x, &r.y, &r.width, &r.height,
                    op) != 5 ||
        std::string(op) != "re") {
      continue;
    }
    r.y = (page_h - r.y - r.height) / kPt - options.margin_m;  // top-left, y down
    r.x = r.x / kPt - options.margin_m;
    r.width /= kPt;
    r.height /= kPt;
    read.black.push_back(r);
  }
  ASSERT_EQ(read.black.size(), drawing.black.size());
  options.caption.clear();
  const cv::Mat png = RasteriseBoard(drawing, options);
  const cv::Mat from_pdf = RasteriseBoard(read, options);
  ASSERT_EQ(png.size(), from_pdf.size());
  EXPECT_EQ(cv::countNonZero(png != from_pdf), 0);
  EXPECT_GT(cv::countNonZero(png == 0), png.total() / 4);  // there is ink
}

INSTANTIATE_TEST_SUITE_P(Boards, BoardPdf,
                         ::testing::Values("charuco:9x7:0.06:0.045:DICT_6X6_1000",
                                           "aprilgrid:6x5:0.07:0.3", "chessboard:9x6:0.03"));

}  // namespace
}  // namespace hoikit
