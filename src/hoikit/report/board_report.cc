#include "hoikit/report/board_report.h"

namespace hoikit {

void PrintBoardPrint(const BoardPrintSummary& s, FILE* file) {
  std::fprintf(file, "wrote %s (%s)\n", s.out.string().c_str(), s.format.c_str());
  std::fprintf(file, "  board   %s, %d black rectangles\n", s.board.c_str(), s.black_rects);
  std::fprintf(file, "  paper   %.1f x %.1f mm with the margins; print at 100 %% scale\n",
               s.width_m * 1000.0, s.height_m * 1000.0);
  if (s.width_px > 0) {
    std::fprintf(file, "  pixels  %d x %d at %g dpi (stored in the PNG)\n", s.width_px,
                 s.height_px, s.dpi);
  }
}

}  // namespace hoikit
