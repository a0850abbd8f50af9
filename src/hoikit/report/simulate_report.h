// What `hoikit simulate box` and `hoikit simulate board-rig` print after writing a
// session: what is where, how large, and the wall time of each part.
#pragma once

#include <cstdio>
#include <filesystem>

#include "hoikit/pipeline/simulate_board_rig_stage.h"
#include "hoikit/pipeline/simulate_box_stage.h"

namespace hoikit {

void PrintBoxSimulation(const std::filesystem::path& out,
                        const BoxSessionOptions& options,
                        const BoxSessionSummary& summary, FILE* file);

// With the `hoikit calibrate` and `hoikit compare` command lines that use the session.
void PrintBoardRigSimulation(const std::filesystem::path& out,
                             const BoardRigSessionOptions& options,
                             const BoardRigSessionSummary& summary, FILE* file);

}  // namespace hoikit
