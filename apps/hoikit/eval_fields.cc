// hoikit eval fields: interaction-field errors (seed 003 §A, ARCTIC's metrics): mean
// distance error per field and its acceleration error (pipeline/eval_fields_stage.h).
#include <cstdio>
#include <memory>

#include "command.h"
#include "common.h"
#include "option_checks.h"
#include "hoikit/pipeline/eval_fields_stage.h"
#include "hoikit/report/eval_report.h"

namespace hoikit::cli {
namespace {

struct FieldsArgs {
  std::string pred, gt;
  double fps = 30.0;
  bool json = false;
};

int Run(const FieldsArgs& a) {
  EvalFieldsOptions options;
  options.fps = a.fps;
  const EvalFieldsSummary summary =
      EvaluateFieldFiles(a.pred, a.gt, options, [](const std::string& field, int frame) {
        PrintEvalFieldFailure(field, frame, stderr);
      });
  if (a.json) {
    std::printf("%s\n", EvalFieldsJson(summary).dump(2).c_str());
  } else {
    PrintEvalFields(summary, stdout);
  }
  return 0;
}

}  // namespace

void AddEvalFields(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "fields", "Interaction-field mean distance error and acceleration error");
  auto a = std::make_shared<FieldsArgs>();
  sub->add_option("--pred", a->pred, "Predicted fields (hoikit fields JSON)")->required();
  sub->add_option("--gt", a->gt, "True fields (hoikit fields JSON)")->required();
  sub->add_option("--fps", a->fps, "Frame rate for the acceleration error (m/s^2)")
      ->check(Above(0));
  sub->add_flag("--json", a->json, "Print a JSON summary on stdout");
  sub->callback([action, a] { *action = [a] { return Run(*a); }; });
}

}  // namespace hoikit::cli
