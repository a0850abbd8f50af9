// hoikit hands <step>: 2D hand keypoints in, 3D hand keypoints out. Each step adds
// itself from its own file (hands_<step>.cc) through kHandsCommands.
#include "commands.h"
#include "common.h"

namespace hoikit::cli {

int RunHands(int argc, char** argv) {
  CLI::App app("Hand keypoints: detect, import, triangulate", "hoikit hands");
  app.require_subcommand(1);
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  SubcommandAction action;
  for (const AddSubcommandFn add : kHandsCommands) add(app, &action);
  // The common flags also after the subcommand, and in its --help.
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    AddCommonFlags(*sub, &flags);
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    return action();
  });
}

}  // namespace hoikit::cli
