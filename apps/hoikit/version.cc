#include <cstdio>

#include "command.h"
#include "common.h"
#include "version.h"

namespace hoikit::cli {

int RunVersion(int argc, char** argv) {
  CLI::App app("Print hoikit's version", "hoikit version");
  return RunGuarded(app, argc, argv, [] {
    std::printf("hoikit %s\n", kVersion);
    return 0;
  });
}

}  // namespace hoikit::cli
