// hoikit eval actions: Top-1 / Top-5 accuracy of action recognition (seed 003 §F;
// pipeline/eval_actions_stage.h, formats in io/benchmarks/action_scores_csv.h).
#include <cstdio>
#include <memory>

#include "command.h"
#include "common.h"
#include "hoikit/pipeline/eval_actions_stage.h"
#include "hoikit/report/eval_actions_report.h"

namespace hoikit::cli {
namespace {

struct ActionsArgs {
  EvalActionsOptions options;
  bool json = false;
};

int Run(const ActionsArgs& a) {
  const EvalActionsSummary summary = EvaluateActions(a.options);
  if (a.json) {
    std::printf("%s\n", EvalActionsJson(summary).dump(2).c_str());
  } else {
    PrintEvalActions(summary, stdout);
  }
  return 0;
}

}  // namespace

void AddEvalActions(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "actions", "Top-1 / Top-5 accuracy of action recognition (seed 003 §F)");
  auto a = std::make_shared<ActionsArgs>();
  sub->add_option("--scores", a->options.scores,
                  "Scores CSV: sample,<class>,<class>,... one score per class (only "
                  "their order matters)")
      ->required();
  sub->add_option("--labels", a->options.labels,
                  "Labels CSV: sample,label (a class name of the scores header)")
      ->required();
  sub->add_option("--top", a->options.ks, "The k of each Top-k accuracy (each >= 1)")
      ->delimiter(',')
      ->capture_default_str();
  sub->add_flag("--json", a->json, "Print a JSON summary on stdout");
  sub->callback([action, a] { *action = [a] { return Run(*a); }; });
}

}  // namespace hoikit::cli
