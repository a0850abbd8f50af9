// hoikit eval <what>: the field's benchmark metrics on prediction files, numerically
// equal to each benchmark's own evaluation code. Each target has its own file
// (eval_<what>.cc).
#include "commands.h"
#include "common.h"

namespace hoikit::cli {

int RunEval(int argc, char** argv) {
  CLI::App app(
      "Benchmark metrics of predictions against ground truth (FreiHAND, HO-3D, "
      "DexYCB, BOP / YCB-Video, interaction fields)",
      "hoikit eval");
  app.require_subcommand(1);
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  SubcommandAction action;
  for (const AddSubcommandFn add : kEvalTargets) add(app, &action);
  // The common flags also after the subcommand, and in its --help.
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    AddCommonFlags(*sub, &flags);
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    return action();
  });
}

}  // namespace hoikit::cli
