// `hoikit board --board SPEC --out FILE.pdf|FILE.svg|FILE.png`: a printable calibration board at
// true size (io/calibration/board_print.h), its spec as the caption.
#pragma once

#include <filesystem>
#include <string>

#include "hoikit/io/calibration/board_print.h"
#include "hoikit/markers/calibration_board.h"

namespace hoikit {

struct BoardPrintSummary {
  std::string board;              // the spec
  std::filesystem::path out;
  std::string format;             // "pdf", "svg" or "png"
  double width_m = 0.0, height_m = 0.0;  // the page: pattern and margins, metres
  int width_px = 0, height_px = 0;       // PNG only
  double dpi = 0.0;                      // PNG only
  int black_rects = 0;                   // ink rectangles drawn
};

// The format follows the extension (.pdf, .svg or .png, any case); another is
// Error(kUsage) with the three that work.
BoardPrintSummary WriteBoardPrint(const CalibrationBoard& board,
                                  const std::filesystem::path& out,
                                  const BoardPrintOptions& options);

}  // namespace hoikit
