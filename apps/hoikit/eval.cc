// hoikit eval <what>: the field's benchmark metrics on prediction files, numerically
// equal to each benchmark's own evaluation code. Each target has its own file
// (eval_<what>.cc).
#include "command_group.h"

namespace hoikit::cli {

int RunEval(int argc, char** argv) {
  CLI::App app(
      "Benchmark metrics of predictions against ground truth (FreiHAND, HO-3D, "
      "DexYCB, BOP / YCB-Video, interaction fields)",
      "hoikit eval");
  return RunCommandGroup(app, kEvalTargets, argc, argv);
}

}  // namespace hoikit::cli
