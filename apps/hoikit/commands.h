// The subcommand table of the hoikit program. Each group lives in its own file and
// exposes Run<Group>(argc, argv): it parses its options with CLI11, calls library code,
// prints, and returns an exit code (0 ok, 2 usage, 3 bad input, 4 device/IO, 1 internal).
#pragma once

#include <string_view>

namespace hoikit::cli {

using CommandFn = int (*)(int argc, char** argv);

struct Command {
  std::string_view name;
  CommandFn run;
  std::string_view summary;
};

int RunVersion(int argc, char** argv);
int RunSimulate(int argc, char** argv);

}  // namespace hoikit::cli
