// hoikit simulate <world>: synthetic capture sessions with exact ground truth. Each
// world registers its own subcommand from its own file (simulate_<world>.cc).
#include "command_group.h"

namespace hoikit::cli {

// The subcommands, each defined in its own file.
void AddSimulateBox(CLI::App& group, SubcommandAction* action);
void AddSimulateHandsMono(CLI::App& group, SubcommandAction* action);
void AddSimulateHandsMultiview(CLI::App& group, SubcommandAction* action);
void AddSimulateBoardRig(CLI::App& group, SubcommandAction* action);
void AddSimulateHandover(CLI::App& group, SubcommandAction* action);
void AddSimulateObjectMarkers(CLI::App& group, SubcommandAction* action);
constexpr AddSubcommandFn kSimulateWorlds[] = {
    AddSimulateBox,      AddSimulateHandsMono, AddSimulateHandsMultiview,
    AddSimulateBoardRig, AddSimulateHandover,  AddSimulateObjectMarkers};

int RunSimulate(int argc, char** argv) {
  CLI::App app("Write a synthetic capture session with exact ground truth",
               "hoikit simulate");
  return RunCommandGroup(app, kSimulateWorlds, argc, argv);
}

}  // namespace hoikit::cli
