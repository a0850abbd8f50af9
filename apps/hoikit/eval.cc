// hoikit eval <what>: the field's benchmark metrics on prediction files, numerically
// equal to each benchmark's own evaluation code. Each target has its own file
// (eval_<what>.cc).
#include "command_group.h"

namespace hoikit::cli {

// The subcommands, each defined in its own file.
void AddEvalHand(CLI::App& group, SubcommandAction* action);
void AddEvalObject(CLI::App& group, SubcommandAction* action);
void AddEvalFields(CLI::App& group, SubcommandAction* action);
void AddEvalActions(CLI::App& group, SubcommandAction* action);
void AddEvalMotion(CLI::App& group, SubcommandAction* action);
void AddEvalGrasp(CLI::App& group, SubcommandAction* action);
constexpr AddSubcommandFn kEvalTargets[] = {AddEvalHand,    AddEvalObject, AddEvalFields,
                                            AddEvalActions, AddEvalMotion, AddEvalGrasp};

int RunEval(int argc, char** argv) {
  CLI::App app(
      "Benchmark metrics of predictions against ground truth (FreiHAND, HO-3D, "
      "DexYCB, BOP / YCB-Video, interaction fields, seed 003's grasp and motion metrics)",
      "hoikit eval");
  return RunCommandGroup(app, kEvalTargets, argc, argv);
}

}  // namespace hoikit::cli
