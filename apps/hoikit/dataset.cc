// hoikit dataset <step>: learning datasets from capture sessions (docs/dataset.md).
// Each step adds itself from its own file (dataset_<step>.cc) through kDatasetCommands.
#include "command_group.h"

namespace hoikit::cli {

// The subcommands, each defined in its own file.
void AddDatasetExport(CLI::App& group, SubcommandAction* action);
void AddDatasetCheck(CLI::App& group, SubcommandAction* action);
constexpr AddSubcommandFn kDatasetCommands[] = {AddDatasetExport, AddDatasetCheck};

int RunDataset(int argc, char** argv) {
  CLI::App app("Learning datasets from capture sessions: export, check (docs/dataset.md)",
               "hoikit dataset");
  return RunCommandGroup(app, kDatasetCommands, argc, argv);
}

}  // namespace hoikit::cli
