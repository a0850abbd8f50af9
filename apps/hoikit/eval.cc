// hoikit eval <what>: the field's benchmark metrics on prediction files, numerically
// equal to each benchmark's own evaluation code. Each target has its own file
// (eval_<what>.cc).
#include <iterator>
#include <vector>

#include "command_group.h"

namespace hoikit::cli {

// eval_grasp.cc (declared here rather than in commands.h, which every command includes).
void AddEvalGrasp(CLI::App& group, SubcommandAction* action);

int RunEval(int argc, char** argv) {
  CLI::App app(
      "Benchmark metrics of predictions against ground truth (FreiHAND, HO-3D, "
      "DexYCB, BOP / YCB-Video, interaction fields, seed 003's grasp and motion metrics)",
      "hoikit eval");
  std::vector<AddSubcommandFn> targets(std::begin(kEvalTargets), std::end(kEvalTargets));
  targets.push_back(AddEvalGrasp);
  return RunCommandGroup(app, targets, argc, argv);
}

}  // namespace hoikit::cli
