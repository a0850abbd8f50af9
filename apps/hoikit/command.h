// The shapes of hoikit's subcommands. A group (`hoikit eval`) is a CommandFn listed in
// main.cc's table; it parses its options with CLI11, calls one pipeline stage, prints
// through report/, and returns an exit code (0 ok, 2 usage, 3 bad input, 4 device/IO,
// 1 internal). Its subcommands (`hoikit eval hand`) each live in their own file and add
// themselves to the group's CLI::App through an AddSubcommandFn listed in the group's
// file. Nothing here names a command, so adding one recompiles only the files that list
// it (main.cc or the group's file) and its own.
#pragma once

#include <functional>
#include <string_view>

namespace CLI {
class App;
}

namespace hoikit::cli {

using CommandFn = int (*)(int argc, char** argv);

struct Command {
  std::string_view name;
  CommandFn run;
  std::string_view summary;
};

// What the chosen subcommand runs once parsing is done. Options live in the closure
// (heap), not in globals.
using SubcommandAction = std::function<int()>;
using AddSubcommandFn = void (*)(CLI::App& group, SubcommandAction* action);

}  // namespace hoikit::cli
