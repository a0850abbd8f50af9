// hoikit eval motion: the motion-forecasting errors J_e, T_e, R_e of seed 003 §F,
// Eq. 12 (pipeline/eval_motion_stage.h, format in io/benchmarks/motion_csv.h).
#include <cstdio>
#include <memory>

#include "command.h"
#include "common.h"
#include "hoikit/pipeline/eval_motion_stage.h"
#include "hoikit/report/eval_motion_report.h"

namespace hoikit::cli {
namespace {

struct MotionArgs {
  std::string pred, gt;
  bool json = false;
};

int Run(const MotionArgs& a) {
  const EvalMotionSummary summary = EvaluateMotion(a.pred, a.gt);
  if (a.json) {
    std::printf("%s\n", EvalMotionJson(summary).dump(2).c_str());
  } else {
    PrintEvalMotion(summary, stdout);
  }
  return 0;
}

}  // namespace

void AddEvalMotion(CLI::App& group, SubcommandAction* action) {
  CLI::App* sub = group.add_subcommand(
      "motion",
      "Motion forecasting errors J_e (joints), T_e (object translation), R_e (object "
      "rotation) of seed 003 Eq. 12, per horizon and their mean");
  auto a = std::make_shared<MotionArgs>();
  sub->add_option("--pred", a->pred,
                  "Predicted frames CSV: horizon,frame,j0_x..jN_z (m),tx,ty,tz (m),r00..r22")
      ->required();
  sub->add_option("--gt", a->gt, "True frames CSV, the same columns")->required();
  sub->add_flag("--json", a->json, "Print a JSON summary on stdout (SI units)");
  sub->callback([action, a] { *action = [a] { return Run(*a); }; });
}

}  // namespace hoikit::cli
