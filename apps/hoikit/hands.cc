// hoikit hands <step>: 2D hand keypoints in, 3D hand keypoints out. Each step adds
// itself from its own file (hands_<step>.cc) through kHandsCommands.
#include "command_group.h"

namespace hoikit::cli {

// The subcommands, each defined in its own file.
void AddHandsImport(CLI::App& group, SubcommandAction* action);
void AddHandsTriangulate(CLI::App& group, SubcommandAction* action);
void AddHandsDetect(CLI::App& group, SubcommandAction* action);
void AddHandsFit(CLI::App& group, SubcommandAction* action);
constexpr AddSubcommandFn kHandsCommands[] = {AddHandsDetect, AddHandsImport,
                                              AddHandsTriangulate, AddHandsFit};

int RunHands(int argc, char** argv) {
  CLI::App app("Hand keypoints: detect, import, triangulate", "hoikit hands");
  return RunCommandGroup(app, kHandsCommands, argc, argv);
}

}  // namespace hoikit::cli
