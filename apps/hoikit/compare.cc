// hoikit compare SESSION: results/ against ground_truth/ of a synthetic session.
// hoikit compare --rig EST.yaml --truth GT.yaml: one rig file against the true one
// (hoikit compare DIR does that for a folder of hoikit simulate board-rig).
#include <cstdio>

#include "command.h"
#include "common.h"
#include "hoikit/pipeline/compare_stage.h"
#include "hoikit/report/compare_report.h"

namespace hoikit::cli {

int RunCompare(int argc, char** argv) {
  CLI::App app("Compare a synthetic session's results with its ground truth",
               "hoikit compare");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  std::string session, rig, truth;
  bool json = false;
  app.add_option("session", session,
                 "Synthetic session folder (hoikit simulate box), or a folder of hoikit "
                 "simulate board-rig (compares its results/rig.yaml)");
  app.add_option(
      "--rig", rig,
      "A rig YAML to compare (e.g. from hoikit calibrate --images with several "
      "cameras), instead of a session");
  app.add_option("--truth", truth,
                 "The true rig YAML for --rig (e.g. ground_truth/rig.yaml of hoikit "
                 "simulate board-rig)");
  app.add_flag("--json", json, "Print a JSON summary on stdout");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    const CompareSummary summary = CompareResults({session, rig, truth});
    PrintCompareReport(summary, json, stdout);
    return 0;
  });
}

}  // namespace hoikit::cli
