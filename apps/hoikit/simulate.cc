#include "commands.h"
#include "common.h"

namespace hoikit::cli {

int RunSimulate(int argc, char** argv) {
  CLI::App app("Write a synthetic capture session with exact ground truth",
               "hoikit simulate");
  app.require_subcommand(1);
  return RunGuarded(app, argc, argv, [] { return 0; });
}

}  // namespace hoikit::cli
