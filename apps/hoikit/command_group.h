// A command group: `hoikit eval`, `hoikit simulate`, … whose subcommands each live in
// their own file and add themselves to the group's CLI::App (command.h).
#pragma once

#include <CLI/CLI.hpp>
#include <span>

#include "command.h"

namespace hoikit::cli {

// Runs a group whose subcommands are already added to `group`: adds the common flags
// (--threads, --quiet, --verbose) to the group and to every subcommand, so they work
// after the subcommand too and show in its --help; parses argv under RunGuarded's
// error-to-exit-code mapping; then runs `action`, which the chosen subcommand's
// callback set, or `fallback` when no subcommand was chosen (the group must then allow
// none: require_subcommand(0, 1)).
int RunCommandGroup(CLI::App& group, int argc, char** argv, const SubcommandAction& action,
                    const SubcommandAction& fallback = {});

// The common case: exactly one of `subcommands` is required.
int RunCommandGroup(CLI::App& group, std::span<const AddSubcommandFn> subcommands,
                    int argc, char** argv);

}  // namespace hoikit::cli
