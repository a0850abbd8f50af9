#include "command_group.h"

#include "common.h"

namespace hoikit::cli {

int RunCommandGroup(CLI::App& group, int argc, char** argv, const SubcommandAction& action,
                    const SubcommandAction& fallback) {
  CommonFlags flags;
  AddCommonFlags(group, &flags);
  for (CLI::App* sub : group.get_subcommands([](CLI::App*) { return true; }))
    AddCommonFlags(*sub, &flags);
  return RunGuarded(group, argc, argv, [&] {
    ApplyCommonFlags(flags);
    return action ? action() : fallback();
  });
}

int RunCommandGroup(CLI::App& group, std::span<const AddSubcommandFn> subcommands,
                    int argc, char** argv) {
  group.require_subcommand(1);
  SubcommandAction action;
  for (const AddSubcommandFn add : subcommands) add(group, &action);
  return RunCommandGroup(group, argc, argv, action);
}

}  // namespace hoikit::cli
