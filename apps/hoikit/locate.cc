// hoikit locate SESSION: camera poses in the box frame from its ArUco markers
// (seed 004 §5.2.1); writes results/rig.yaml.
#include <cstdio>

#include "command.h"
#include "common.h"
#include "hoikit/pipeline/locate_stage.h"
#include "hoikit/report/locate_report.h"

namespace hoikit::cli {

int RunLocate(int argc, char** argv) {
  CLI::App app("Locate every camera in the box frame from the box's markers",
               "hoikit locate");
  CommonFlags flags;
  AddCommonFlags(app, &flags);
  std::string session;
  bool json = false;
  app.add_option("session", session, "Session folder (after hoikit calibrate)")
      ->required();
  app.add_flag("--json", json, "Print a JSON summary on stdout");
  return RunGuarded(app, argc, argv, [&] {
    ApplyCommonFlags(flags);
    const LocateSummary summary = LocateSession(session, {});
    PrintLocateReport(summary, json, stdout, stderr);
    return summary.NumFailed() > 0 ? 3 : 0;
  });
}

}  // namespace hoikit::cli
