// hoikit object <step>: object meshes and their poses. Each step adds itself from its
// own file (object_<step>.cc) through kObjectCommands.
#include "command_group.h"

namespace hoikit::cli {

// The subcommands, each defined in its own file.
void AddObjectRegister(CLI::App& group, SubcommandAction* action);
constexpr AddSubcommandFn kObjectCommands[] = {AddObjectRegister};

int RunObject(int argc, char** argv) {
  CLI::App app("Object meshes and their poses: register a mesh to its surface markers",
               "hoikit object");
  return RunCommandGroup(app, kObjectCommands, argc, argv);
}

}  // namespace hoikit::cli
