// hoikit dataset <step>: learning datasets from capture sessions (docs/dataset.md).
// Each step adds itself from its own file (dataset_<step>.cc) through kDatasetCommands.
#include "commands.h"
#include "common.h"

namespace hoikit::cli {

int RunDataset(int argc, char** argv) {
  CLI::App app("Learning datasets from capture sessions: export, check (docs/dataset.md)",
               "hoikit dataset");
  app.require_subcommand(1);
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  SubcommandAction action;
  for (const AddSubcommandFn add : kDatasetCommands) add(app, &action);
  // The common flags also after the subcommand, and in its --help.
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    AddCommonFlags(*sub, &flags);
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    return action();
  });
}

}  // namespace hoikit::cli
