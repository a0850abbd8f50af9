// hoikit board: a printable calibration board at true size.
//   hoikit board --board SPEC --out board.pdf|board.svg|board.png [--dpi 300]
//                [--margin-m 0.01]
#include <cstdio>

#include "command.h"
#include "common.h"
#include "option_checks.h"
#include "hoikit/pipeline/board_print_stage.h"
#include "hoikit/report/board_report.h"

namespace hoikit::cli {

int RunBoard(int argc, char** argv) {
  CLI::App app("Write a printable calibration board (PDF, SVG or PNG) at true size",
               "hoikit board");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  std::string board_text, out;
  BoardPrintOptions options;
  app.add_option("--board", board_text,
                 "The board: chessboard:COLSxROWS:SQUARE_M, "
                 "charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT[:legacy] or "
                 "aprilgrid:COLSxROWS:TAG_M:SPACING (metres; docs/boards.md)")
      ->required();
  app.add_option("--out", out,
                 "Output file: .pdf (vector, one page of the board's true size in points: "
                 "print at actual size, not fit to page), .svg (vector, width and height "
                 "in mm: print at 100 % scale) or .png (raster at --dpi, the resolution "
                 "stored in the file)")
      ->required();
  app.add_option("--dpi", options.dpi, "PNG resolution, dots per inch (30-2400)")
      ->check(Between(30, 2400))
      ->capture_default_str();
  app.add_option("--margin-m", options.margin_m,
                 "White border around the pattern, metres (quiet zone for the detectors)")
      ->check(Between(0, 1))
      ->capture_default_str();
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    const BoardPrintSummary summary =
        WriteBoardPrint(CalibrationBoard::Parse(board_text), out, options);
    PrintBoardPrint(summary, stdout);
    return 0;
  });
}

}  // namespace hoikit::cli
