// hoikit object <step>: object meshes and their poses. Each step adds itself from its
// own file (object_<step>.cc) through kObjectCommands.
#include "commands.h"
#include "common.h"

namespace hoikit::cli {

int RunObject(int argc, char** argv) {
  CLI::App app("Object meshes and their poses: register a mesh to its surface markers",
               "hoikit object");
  app.require_subcommand(1);
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  SubcommandAction action;
  for (const AddSubcommandFn add : kObjectCommands) add(app, &action);
  // The common flags also after the subcommand, and in its --help.
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    AddCommonFlags(*sub, &flags);
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    return action();
  });
}

}  // namespace hoikit::cli
