// The interactive menu of `hoikit acquire` (seed 004 §5.1's acquisition program): every
// action of the scripted subcommands, chosen by number, with prompts for their values.
#pragma once

#include <cstdio>
#include <string>

#include "acquire_common.h"

namespace hoikit::cli {

// Connects to the box and runs the menu, reading choices from `in` and writing to
// `out`, until `0` or the end of `in`. Captures go to the session folder `session`
// (changeable in the menu). An action that fails prints its error and the menu goes
// on. Returns the exit code (0).
int RunAcquireMenu(const AcquireArgs& args, const std::string& session, FILE* in, FILE* out);

}  // namespace hoikit::cli
