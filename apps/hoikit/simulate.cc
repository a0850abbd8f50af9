// hoikit simulate <world>: synthetic capture sessions with exact ground truth. Each
// world registers its own subcommand from its own file (simulate_<world>.cc).
#include "command_group.h"

namespace hoikit::cli {

int RunSimulate(int argc, char** argv) {
  CLI::App app("Write a synthetic capture session with exact ground truth",
               "hoikit simulate");
  return RunCommandGroup(app, kSimulateWorlds, argc, argv);
}

}  // namespace hoikit::cli
