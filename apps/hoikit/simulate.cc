// hoikit simulate <world>: synthetic capture sessions with exact ground truth. Each
// world registers its own subcommand from its own file (simulate_<world>.cc).
#include "commands.h"
#include "common.h"

namespace hoikit::cli {

int RunSimulate(int argc, char** argv) {
  CLI::App app("Write a synthetic capture session with exact ground truth",
               "hoikit simulate");
  app.require_subcommand(1);
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  SubcommandAction action;
  for (const AddSubcommandFn add : kSimulateWorlds) add(app, &action);
  // The common flags also after the subcommand, and in its --help.
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    AddCommonFlags(*sub, &flags);
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    return action();
  });
}

}  // namespace hoikit::cli
