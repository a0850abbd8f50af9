// What `hoikit board` prints: the file written, its size on paper and in pixels.
#pragma once

#include <cstdio>

#include "hoikit/pipeline/board_print_stage.h"

namespace hoikit {

void PrintBoardPrint(const BoardPrintSummary& summary, FILE* file);

}  // namespace hoikit
