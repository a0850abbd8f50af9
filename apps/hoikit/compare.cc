// hoikit compare SESSION: results/ against ground_truth/ of a synthetic session.
#include <cstdio>

#include "calib_report.h"
#include "commands.h"
#include "common.h"
#include "track_print.h"

namespace hoikit::cli {

int RunCompare(int argc, char** argv) {
  CLI::App app("Compare a synthetic session's results with its ground truth",
               "hoikit compare");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  std::string session;
  bool json = false;
  app.add_option("session", session, "Synthetic session folder")->required();
  app.add_flag("--json", json, "Print a JSON summary on stdout");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    const CompareSummary summary = CompareSession(session);
    if (json) {
      nlohmann::json out = CompareJson(summary, {});
      AddTrackComparisonJson(session, &out);  // issue 4
      std::printf("%s\n", out.dump(2).c_str());
    } else {
      PrintCompare(summary, stdout);
      PrintTrackComparison(session, stdout);  // issue 4
    }
    return 0;
  });
}

}  // namespace hoikit::cli
