// Printable calibration boards (`hoikit board`): the board's drawing
// (markers/board_drawing.h) on white paper with a margin, at true size.
// - SVG: width and height in millimetres, one <rect> per black cell, so any printer
//   driver prints it at 100 % scale at its true size; the spec is in a <title> and a
//   caption below the pattern (outside the margin's quiet zone).
// - PNG: 8-bit grey at `dpi` dots per inch with the resolution stored in a pHYs chunk
//   (dots per metre), so a viewer or printer that honours it prints at true size;
//   each pixel is black when its centre falls in a black rectangle, so edges are off by
//   at most half a dot (0.04 mm at 300 dpi).
// - PDF (1.4, written directly): one page whose MediaBox is the pattern plus its
//   margins in points (1 pt = 1/72 in; 0.56 m = 1587.4016 pt), every black cell a
//   filled rectangle (`x y w h re f`, PDF's y up from the bottom-left), coordinates to
//   1e-4 pt (35 nm); the caption below the pattern in Helvetica, the spec in /Title.
//   Print at "actual size" (not "fit to page").
// All written atomically (core/atomic_file.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

#include "hoikit/markers/board_drawing.h"

namespace hoikit {

struct BoardPrintOptions {
  double margin_m = 0.01;  // white border around the pattern, metres
  double dpi = 300.0;      // PNG only, dots per inch
  std::string caption;     // printed below the pattern (SVG, PDF), e.g. the spec

  void Check() const;
};

void WriteBoardSvg(const std::filesystem::path& path, const BoardDrawing& drawing,
                   const BoardPrintOptions& options);

void WriteBoardPdf(const std::filesystem::path& path, const BoardDrawing& drawing,
                   const BoardPrintOptions& options);

// The board as a grey image (255 paper, 0 ink) at options.dpi, with the margin.
cv::Mat RasteriseBoard(const BoardDrawing& drawing, const BoardPrintOptions& options);
// Returns the image's size in pixels.
cv::Size WriteBoardPng(const std::filesystem::path& path, const BoardDrawing& drawing,
                       const BoardPrintOptions& options);

}  // namespace hoikit
