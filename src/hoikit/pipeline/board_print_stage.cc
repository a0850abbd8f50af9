#include "hoikit/pipeline/board_print_stage.h"

#include <algorithm>
#include <cctype>

#include "hoikit/core/error.h"
#include "hoikit/markers/board_drawing.h"

namespace hoikit {

BoardPrintSummary WriteBoardPrint(const CalibrationBoard& board,
                                  const std::filesystem::path& out,
                                  const BoardPrintOptions& options) {
  options.Check();
  board.Check();
  std::string ext = out.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (ext != ".png" && ext != ".svg" && ext != ".pdf") {
    ThrowUsage("--out " + out.string() + ": a board is written as .pdf, .svg or .png",
               "name the file .pdf (vector, true size in points; print at actual size), "
               ".svg (vector, true size in mm) or .png (raster at --dpi)");
  }
  BoardPrintOptions print = options;
  if (print.caption.empty()) print.caption = board.ToString();
  const BoardDrawing drawing = DrawBoard(board);
  BoardPrintSummary summary;
  summary.board = board.ToString();
  summary.out = out;
  summary.format = ext.substr(1);
  summary.width_m = drawing.width_m + 2 * options.margin_m;
  summary.height_m = drawing.height_m + 2 * options.margin_m;
  summary.black_rects = static_cast<int>(drawing.black.size());
  if (ext == ".svg") {
    WriteBoardSvg(out, drawing, print);
  } else if (ext == ".pdf") {
    WriteBoardPdf(out, drawing, print);
  } else {
    const cv::Size size = WriteBoardPng(out, drawing, print);
    summary.width_px = size.width;
    summary.height_px = size.height;
    summary.dpi = options.dpi;
  }
  return summary;
}

}  // namespace hoikit
